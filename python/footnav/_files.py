"""A cohort's tables on disk: strides and summaries as CSV, or Parquet when pyarrow is
installed."""

import csv
import importlib.util
import os

FILE_FORMATS = ("auto", "csv", "parquet")


def _has_pyarrow():
    return importlib.util.find_spec("pyarrow") is not None


def resolve_file_format(file_format):
    """The format a folder gets: "auto" is Parquet when pyarrow is installed, else CSV."""
    if file_format not in FILE_FORMATS:
        raise ValueError(f"file_format: {file_format!r} is not one of {', '.join(FILE_FORMATS)}")
    if file_format == "auto":
        return "parquet" if _has_pyarrow() else "csv"
    if file_format == "parquet" and not _has_pyarrow():
        raise ValueError("file_format='parquet' needs pyarrow (Debian 12 has no package of it)")
    return file_format


def _write_csv(table, path):
    if hasattr(table, "to_csv"):
        table.to_csv(path, index=False)
        return
    names = list(table)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        # str of a Python float reads back as the same double; NaN is left empty, as pandas does.
        for row in zip(*(table[k].tolist() for k in names)):
            w.writerow(["" if isinstance(v, float) and v != v else v for v in row])


def _write_parquet(table, path):
    if hasattr(table, "to_parquet"):
        table.to_parquet(path, index=False)
        return
    import pyarrow as pa
    import pyarrow.parquet as pq

    pq.write_table(pa.table({k: list(v) if v.dtype == object else v for k, v in table.items()}), path)


def write_tables(strides, summaries, out_dir, file_format):
    """Writes strides.<ext> and summaries.<ext> into out_dir (made if missing); returns the two
    paths."""
    os.makedirs(out_dir, exist_ok=True)
    ext = resolve_file_format(file_format)
    write = _write_parquet if ext == "parquet" else _write_csv
    paths = []
    for name, table in (("strides", strides), ("summaries", summaries)):
        path = os.path.join(out_dir, f"{name}.{ext}")
        write(table, path)
        paths.append(path)
    return paths
