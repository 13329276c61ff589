// `footnav eval --manifest M --html OUT.html`: every recording of the manifest read, tracked
// and evaluated as by eval::evaluate_recording (same metrics), and in the same pass its own
// report written next to the page (OUT_reports/<id>.html); then one page with the table, a
// small top view per recording, and links to the reports.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "footnav/eval/manifest.hpp"
#include "footnav/eval/results.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

struct RecordingThumb {
  std::string svg;          ///< small top view, or empty when the recording failed
  std::string report_href;  ///< relative link to its report, or empty
};

struct ManifestReport {
  eval::ManifestResults results;
  std::vector<RecordingThumb> thumbs;  ///< one per recording, in manifest order
  std::vector<std::string> errors;     ///< reports that could not be written
};

/// Runs the manifest with `jobs` threads (0: one per core), writing each recording's report
/// into `reports_dir` (created) and naming it `href_prefix` + id + ".html" in the thumbs.
/// `on_done` (may be empty) is called once per finished recording, from the worker threads.
ManifestReport run_manifest_report(const eval::Manifest& manifest, const std::string& method,
                                   unsigned jobs, const std::filesystem::path& reports_dir,
                                   const std::string& href_prefix,
                                   const std::function<void()>& on_done = {});

/// The summary page: title, the results table (medians last) and the thumbnails.
std::string eval_page_html(const ManifestReport& report, const std::string& title);

/// A file name made of the id's letters, digits, '-', '_' and '.' (others become '_').
std::string safe_file_name(const std::string& id);

}  // namespace footnav::report
