#include "report/report.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "crossdyn/engine.hpp"
#include "io/files.hpp"
#include "io/interrupt.hpp"
#include "report/animation.hpp"
#include "report/gnuplot.hpp"
#include "results/document.hpp"

namespace crossdyn::report {
namespace {

namespace fs = std::filesystem;

void require(bool ok, const std::string& source, const std::string& what) {
  if (!ok) throw InputError(source + ": not a crossdyn results document: " + what);
}

// Our own outputs from an earlier report, so a smaller suite leaves no stale plot.
void remove_old_outputs(const fs::path& dir) {
  for (const auto& [sub, exts] : {std::pair{"plots", std::vector<std::string>{".svg", ".gp"}},
                                  std::pair{"data", std::vector<std::string>{".csv"}}}) {
    std::error_code ec;
    if (!fs::is_directory(dir / sub, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir / sub, ec))
      for (const std::string& ext : exts)
        if (entry.is_regular_file() && entry.path().extension() == ext) fs::remove(entry.path(), ec);
  }
}

}  // namespace

Json load_results(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the results file");
  std::stringstream s;
  s << in.rdbuf();
  Json j;
  try {
    j = Json::parse(s.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  check_results(j, path);
  return j;
}

void check_results(const Json& r, const std::string& source) {
  require(r.is_object(), source, "the top level is not an object");
  require(r.contains("format") && r["format"].is_string(), source, "no \"format\" field");
  const std::string format = r["format"];
  require(
      format == results::kResultsFormat, source,
      "format \"" + format + "\" is not " + results::kResultsFormat +
          (format == "crossdyn-results/1" ? " (an older crossdyn wrote it: run the suite again with this one)"
                                          : " (written by a different crossdyn?)"));
  for (const char* key : {"suite", "provenance", "summary"})
    require(r.contains(key) && r[key].is_object(), source,
            std::string("field \"") + key + "\" missing or not an object");
  for (const char* key : {"models", "engines", "scenarios", "checks"})
    require(r.contains(key) && r[key].is_array(), source,
            std::string("field \"") + key + "\" missing or not an array");
  require(!r["models"].empty(), source, "no models");
  for (const Json& m : r["models"])
    require(m.is_object() && m.contains("name") && m["name"].is_string() && m.contains("links") &&
                m["links"].is_array(),
            source, "a model without name or links");
  for (std::size_t i = 0; i < r["scenarios"].size(); ++i) {
    const Json& sc = r["scenarios"][i];
    const std::string where = "scenarios[" + std::to_string(i) + "]";
    require(sc.is_object() && sc.contains("name") && sc["name"].is_string(), source, where + ".name missing");
    require(sc.contains("params") && sc["params"].is_object(), source, where + ".params missing");
    require(sc.contains("runs") && sc["runs"].is_array(), source, where + ".runs missing");
    require(sc.contains("model") && sc["model"].is_string(), source, where + ".model missing");
    require(!sc.contains("figures") || sc["figures"].is_array(), source, where + ".figures is not a list");
    for (const Json& run : sc["runs"])
      require(run.is_object() && run.contains("engine"), source, where + ": a run without engine");
  }
  for (const Json& e : r["engines"])
    require(e.is_object() && e.contains("label"), source, "an engine without label");
  for (const Json& c : r["checks"])
    require(c.is_object() && c.contains("engine") && c.contains("status"), source,
            "a check without engine or status");
}

void write_report(const Json& results, const std::string& dir, const RenderInfo& info,
                  const std::string& gnuplot) {
  check_results(results, info.results_source);
  std::vector<ScenarioFigures> figures;
  Document doc;
  try {
    Names names;
    const EngineGroups groups = engine_groups(results["engines"]);
    for (const Json& sc : results["scenarios"]) {
      const std::string label = scenario_label(results, sc);
      figures.push_back(scenario_figures(sc, label, file_stem(label), groups, names));
      if (const auto motion = arm_animation(results, sc, label, groups))
        figures.back().animations.emplace_back(
            animation_figure(*motion, "plots/" + names.unique(file_stem(label) + "__arm_motion") + ".svg"),
            animation_svg(*motion));
    }
    fs::create_directories(fs::path(dir));
    remove_old_outputs(dir);
    for (const ScenarioFigures& f : figures) {
      for (const DataFile& d : f.data) io::write_file_atomic(dir + "/" + d.path, d.text);
      for (const auto& [fig, svg] : f.animations) io::write_file_atomic(dir + "/" + fig.images.front(), svg);
      for (const Plot& p : f.plots) {
        io::write_file_atomic(dir + "/" + script_path(p), gnuplot_script(p));
        const fs::path image = fs::path(dir) / image_path(p);
        // While gnuplot draws it, the image is a temporary file: a signal
        // removes it with gnuplot killed (io/interrupt.hpp).
        io::register_temp_file(image.string());
        try {
          run_gnuplot(gnuplot, dir, script_path(p));
        } catch (...) {
          io::unregister_temp_file(image.string());
          std::error_code ec;
          fs::remove(image, ec);  // no half-drawn plot left behind
          throw;
        }
        io::unregister_temp_file(image.string());
        std::error_code ec;
        if (!fs::exists(image, ec) || fs::file_size(image, ec) == 0)
          throw std::runtime_error("gnuplot wrote no image for " + dir + "/" + script_path(p));
      }
    }
    doc = build_document(results, figures, info);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(info.results_source + ": unexpected content in the results document (" + e.what() + ")");
  }
  io::write_file_atomic(dir + "/report.md", render_markdown(doc));
  io::write_file_atomic(dir + "/index.html", render_html(doc, dir));
  io::write_file_atomic(dir + "/results.json", results.dump(1) + "\n");
}

}  // namespace crossdyn::report
