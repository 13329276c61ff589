"""The footnav Python package: the compiled module footnav._core built by the project's own
CMake (the same sources and flags as `cmake --build`), with the pure-Python files and type
stubs of python/footnav. docs/python.md says how to install it.

Environment: CMAKE_BUILD_PARALLEL_LEVEL (jobs, default all cores), FOOTNAV_CMAKE_ARGS (more
-D options, space separated), FOOTNAV_NO_CLI=1 (leave the `footnav` command out)."""

import importlib.util
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(footnav VERSION ([0-9.]+)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no `project(footnav VERSION x.y.z)`")
    return m.group(1)


class CMakeExtension(Extension):
    """An extension that CMake builds: setuptools only names it."""

    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        for module, package in (("numpy", "python3-numpy"), ("pybind11", "python3-pybind11")):
            if importlib.util.find_spec(module) is None:
                # Else CMake fails later with a page of output about a missing NumPy component.
                sys.exit(f"footnav: {sys.executable} has no {module} (Debian: {package}, for /usr/bin/python3; "
                         "a venv needs --system-site-packages)")
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).resolve()
        build_dir = pathlib.Path(self.build_temp).resolve() / "cmake"
        args = [
            f"-DPython3_EXECUTABLE={sys.executable}",  # the interpreter pip runs, a venv's too
            "-DCMAKE_BUILD_TYPE=Release",
            "-DFOOTNAV_BUILD_TESTS=OFF",
            "-DFOOTNAV_PYTHON=ON",
        ]
        import pybind11  # its CMake files, wherever this interpreter's pybind11 keeps them

        args.append(f"-Dpybind11_DIR={pybind11.get_cmake_dir()}")
        if shutil.which("ccache") and "CMAKE_CXX_COMPILER_LAUNCHER" not in os.environ:
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        args += shlex.split(os.environ.get("FOOTNAV_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        targets = ["footnav_python"] + ([] if os.environ.get("FOOTNAV_NO_CLI") == "1" else ["footnav"])

        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), *args], check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "-j", jobs, "--target", *targets], check=True)

        built = sorted((build_dir / "python" / "footnav").glob("_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"{build_dir}/python/footnav: expected one _core*.so, found {len(built)}")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)
        if "footnav" in targets:
            # The command line beside the module, started by the `footnav` entry point (_cli.py).
            cli = target.parent / "bin" / "footnav"
            cli.parent.mkdir(exist_ok=True)
            shutil.copy2(build_dir / "apps" / "footnav" / "footnav", cli)


setup(
    name="footnav",
    version=project_version(),
    description="Foot-mounted IMU navigation: an IMU's signals to a walking trajectory (C++ core)",
    long_description=(ROOT / "README.md").read_text(),
    long_description_content_type="text/markdown",
    python_requires=">=3.9",
    install_requires=["numpy"],
    extras_require={"cohort": ["dask", "distributed", "pandas"]},
    packages=["footnav"],
    package_dir={"footnav": "python/footnav"},
    package_data={"footnav": ["_core.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("footnav._core")],
    cmdclass={"build_ext": CMakeBuild},
    entry_points={"console_scripts": ["footnav = footnav._cli:main"]},
    zip_safe=False,
)
