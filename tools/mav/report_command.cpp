#include "report_command.hpp"

#include "sysid_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mavstack/common/paths.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/report/flight_report.hpp"
#include "mavstack/report/report_output.hpp"
#include "cli_args.hpp"
#include "recording_loader.hpp"

namespace mavstack::tools {
namespace {
constexpr int kExitPlots = 3;
constexpr std::size_t kPlotDecimation = 10;  // plot every 10th sample; statistics use all of them

// The first executable `name` on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "";
  for (std::size_t begin = 0; begin <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string candidate = (end > begin ? dirs.substr(begin, end - begin) : ".") + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate;
    begin = end + 1;
  }
  return {};
}

// Runs `program script` in `dir`; true if it exited 0.
bool run_in(const std::string& dir, const std::string& program, std::vector<std::string> args) {
  args.insert(args.begin(), program);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  pid_t waited;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  return waited == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

int usage() {
  std::fprintf(stderr,
               "usage: mav report FILE.mcap [--json] [--out DIR] [--vehicle VEHICLE.yaml]\n"
               "  --vehicle  with a flight phase named 'excitation': identify k on it (mav sysid) and plot the\n"
               "             convergence (the paper's Fig. 5) against this physical-form vehicle's k\n"
               "A damaged or truncated FILE is reported up to its last good record, with a warning on stderr\n"
               "naming what was lost; that alone does not change the exit status (0). Exit 2: FILE cannot be\n"
               "opened or is not MCAP.\n");
  return kExitUsage;
}
}  // namespace

int run_report(const std::vector<std::string>& args) {
  std::string out_dir, vehicle;
  bool json = false;
  std::vector<std::string> files;
  try {
    files = ArgParser().flag("--json", &json).value("--out", &out_dir).value("--vehicle", &vehicle).parse(args);
  } catch (const UsageError&) {
    return usage();
  }
  if (files.size() != 1) return usage();
  const std::string& file = files[0];
  if (out_dir.empty()) {
    const std::filesystem::path p(file);
    out_dir = (p.extension() == ".mcap" ? (p.parent_path() / p.stem()).string() : file) + "_report";
  }

  report::Recording recording;
  try {
    recording = report::load_recording(file);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "mav report: %s\n", e.what());
    return kExitUsage;
  }
  if (!recording.damage_warning.empty()) std::fprintf(stderr, "mav report: %s\n", recording.damage_warning.c_str());
  report::NominalRates nominal;
  for (const dds::TopicInfo& t : dds::TopicCatalog::builtin().topics()) nominal[t.dds_name] = t.rate_hz;
  const report::FlightReport result = report::analyze(recording, nominal);
  for (const std::string& w : result.warnings) std::fprintf(stderr, "[warn] [report] %s\n", w.c_str());

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "mav report: cannot create %s: %s\n", out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  int code = 0;
  std::vector<std::string> plots;
  try {
    const std::vector<report::PlotFile> inputs = report::write_plot_inputs(recording, result, out_dir, kPlotDecimation);
    const std::string gnuplot = find_on_path("gnuplot");
    if (gnuplot.empty()) {
      std::fprintf(stderr,
                   "[warn] [report] gnuplot not found on PATH: no plots drawn (install gnuplot-nox; the "
                   "scripts are in %s)\n",
                   out_dir.c_str());
      code = kExitPlots;
    }
    for (const report::PlotFile& p : inputs) {
      if (gnuplot.empty()) break;
      const std::filesystem::path image = std::filesystem::path(out_dir) / p.image;
      std::filesystem::remove(image, ec);  // a stale image from an earlier run is no proof of this one
      if (run_in(out_dir, gnuplot, {p.script}) && std::filesystem::file_size(image, ec) > 0) {
        plots.push_back(p.image);
      } else {
        std::fprintf(stderr, "[warn] [report] gnuplot %s failed: no %s\n", p.script.c_str(), p.image.c_str());
        code = kExitPlots;
      }
    }
    bool excitation = false;
    for (const auto& p : result.phases) excitation = excitation || p.name == "excitation";
    if (!vehicle.empty() && excitation) {
      // Parameter identification on the excitation phase: estimates in sysid.txt, history in sysid.csv,
      // the convergence plot from sysid/convergence.gp of the data folder.
      const std::filesystem::path dir(out_dir);
      RecordingOptions o{vehicle, (dir / "identified_vehicle.yaml").string(), "excitation", vehicle,
                         (dir / "sysid.csv").string()};
      std::FILE* text_out = std::fopen((dir / "sysid.txt").c_str(), "w");
      const int rc = text_out ? identify_recording(file, o, text_out) : 1;
      if (text_out) std::fclose(text_out);
      const std::string script = paths::data_file("sysid/convergence.gp");
      const std::string image = "sysid_convergence.png";
      if (rc != 0 || gnuplot.empty() ||
          !run_in(out_dir, gnuplot, {"-e", "csv='sysid.csv'; png='" + image + "'", script})) {
        std::fprintf(stderr, "[warn] [report] identification or its plot failed (see %s/sysid.txt)\n", out_dir.c_str());
        code = kExitPlots;
      } else {
        plots.push_back(image);
      }
    } else if (!vehicle.empty()) {
      std::fprintf(stderr, "[warn] [report] --vehicle: the recording has no phase named 'excitation'\n");
    }
    const std::string text = report::to_json(result, plots);
    write_text(std::filesystem::path(out_dir) / "report.json", text);
    write_text(std::filesystem::path(out_dir) / "index.html", report::to_html(result, plots));
    if (json) {
      std::fputs(text.c_str(), stdout);
    } else {
      std::fputs(report::to_text(result).c_str(), stdout);
      std::printf("\nwrote %s/index.html, report.json and %zu plots\n", out_dir.c_str(), plots.size());
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "mav report: %s\n", e.what());
    return 1;
  }
  return code;
}
}  // namespace mavstack::tools
