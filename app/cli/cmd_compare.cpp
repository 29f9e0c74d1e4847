// swingwrapper compare IN --sizes 500,1000,...: SwingWrapper, the mixed encoder (auto: retiling
// or simplification per part) and quadric decimation + Draco at equal byte budgets, all measured
// against IN (L2 and Hausdorff in % of its diagonal), as a
// table, JSON (--json), CSV (--csv FILE) and a rate-distortion plot (--plot FILE.png, gnuplot).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "command.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct CompareArgs {
  std::string input, csv, plot;
  std::vector<size_t> sizes = {500, 1000, 2000, 4000, 8000, 16000};
  bool json = false;
  bool repair = false;
  bool no_weld = false;
};

struct Row {
  size_t requested = 0;
  bool sw_ok = false, base_ok = false, auto_ok = false;
  std::string sw_error, base_error, auto_error;
  SwingWrapperMeasured sw;
  BaselineResult base;
  MixedMeasured mixed;
};

nlohmann::json measured_json(const MeasuredMesh& m) {
  return {{"bytes", m.bytes},
          {"triangles", m.triangles},
          {"vertices", m.vertices},
          {"l2_pct", m.l2_pct},
          {"hausdorff_pct", m.hausdorff_pct}};
}

nlohmann::json row_json(const Row& r, size_t input_triangles) {
  nlohmann::json j = {{"requested_bytes", r.requested},
                      {"bits_per_input_triangle", 8.0 * static_cast<double>(r.requested) /
                                                      static_cast<double>(input_triangles)}};
  if (r.sw_ok) {
    j["swingwrapper"] = measured_json(r.sw.measured);
    j["swingwrapper"]["length"] = r.sw.edge_length;
    j["swingwrapper"]["angle_bits"] = r.sw.angle_bits;
    j["swingwrapper"]["within_tolerance"] = r.sw.within_tolerance;
  } else {
    j["swingwrapper"] = {{"error", r.sw_error}};
  }
  if (r.base_ok) {
    j["baseline"] = measured_json(r.base.measured);
    j["baseline"]["quantization_bits"] = r.base.quantization_bits;
  } else {
    j["baseline"] = {{"error", r.base_error}};
  }
  if (r.auto_ok) {
    j["auto"] = measured_json(r.mixed.measured);
    j["auto"]["modes"] = r.mixed.modes;
  } else {
    j["auto"] = {{"error", r.auto_error}};
  }
  return j;
}

std::string csv_text(const std::vector<Row>& rows) {
  std::ostringstream out;
  out << "requested_bytes,sw_bytes,sw_triangles,sw_l2_pct,sw_hausdorff_pct,sw_length,"
         "base_bytes,base_triangles,base_qbits,base_l2_pct,base_hausdorff_pct,"
         "auto_bytes,auto_triangles,auto_modes,auto_l2_pct,auto_hausdorff_pct\n";
  for (const Row& r : rows) {
    out << r.requested << ',';
    if (r.sw_ok) {
      out << r.sw.measured.bytes << ',' << r.sw.measured.triangles << ',' << r.sw.measured.l2_pct
          << ',' << r.sw.measured.hausdorff_pct << ',' << r.sw.edge_length << ',';
    } else {
      out << ",,,,,";
    }
    if (r.base_ok) {
      out << r.base.measured.bytes << ',' << r.base.measured.triangles << ','
          << r.base.quantization_bits << ',' << r.base.measured.l2_pct << ','
          << r.base.measured.hausdorff_pct << ',';
    } else {
      out << ",,,,,";
    }
    if (r.auto_ok) {
      const MeasuredMesh& m = r.mixed.measured;
      out << m.bytes << ',' << m.triangles << ',' << r.mixed.modes << ',' << m.l2_pct << ','
          << m.hausdorff_pct;
    } else {
      out << ",,,,";
    }
    out << '\n';
  }
  return out.str();
}

// Writes the data and a gnuplot script to a temporary folder and runs gnuplot into `png`.
Status write_plot(const std::string& png, const std::string& title, const std::vector<Row>& rows) {
  if (!std::filesystem::exists("/usr/bin/gnuplot")) {
    return Status(StatusCode::kUnsupported, png + ": gnuplot is not installed (/usr/bin/gnuplot)");
  }
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path(ec) / ("sww-plot-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir, ec);
  std::ostringstream sw, base, mixed;
  for (const Row& r : rows) {
    if (r.sw_ok) sw << r.sw.measured.bytes << ' ' << r.sw.measured.l2_pct << '\n';
    if (r.base_ok) base << r.base.measured.bytes << ' ' << r.base.measured.l2_pct << '\n';
    if (r.auto_ok) mixed << r.mixed.measured.bytes << ' ' << r.mixed.measured.l2_pct << '\n';
  }
  const std::string sw_path = (dir / "sw.dat").string(), base_path = (dir / "base.dat").string();
  const std::string auto_path = (dir / "auto.dat").string();
  const std::string tmp_png = (dir / "plot.png").string();
  const auto text = [](const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); };
  SWW_RETURN_IF_ERROR(write_file_atomic(sw_path, text(sw.str())));
  SWW_RETURN_IF_ERROR(write_file_atomic(base_path, text(base.str())));
  SWW_RETURN_IF_ERROR(write_file_atomic(auto_path, text(mixed.str())));
  std::ostringstream script;
  script << "set terminal pngcairo size 900,600\nset output '" << tmp_png << "'\n"
         << "set title '" << title << "' noenhanced\nset logscale xy\n"
         << "set xlabel 'file size (bytes)'\nset ylabel 'L2 distance (% of diagonal)'\n"
         << "set grid\nplot '" << sw_path << "' with linespoints lw 2 pt 5 title 'SwingWrapper', '"
         << base_path << "' with linespoints lw 2 pt 9 title 'quadric decimation + Draco', '"
         << auto_path << "' with linespoints lw 2 pt 7 title 'auto (retiling or simplification)'\n";
  const std::string script_path = (dir / "plot.gp").string();
  SWW_RETURN_IF_ERROR(write_file_atomic(script_path, text(script.str())));
  const std::string command = "gnuplot '" + script_path + "' 2>/dev/null";
  if (std::system(command.c_str()) != 0) {
    std::filesystem::remove_all(dir, ec);
    return Status(StatusCode::kIoError, png + ": gnuplot failed");
  }
  Result<std::vector<uint8_t>> image = read_file(tmp_png);
  std::filesystem::remove_all(dir, ec);
  if (!image.is_ok()) return image.status();
  return write_file_atomic(png, *image);
}

void print_table(const CompareArgs& args, const IndexedMesh& mesh, const std::vector<Row>& rows) {
  std::printf("%s: %zu triangles; L2 and Hausdorff in %% of the bounding box diagonal\n\n",
              args.input.c_str(), mesh.num_triangles());
  std::printf("%8s %6s | %-36s | %-40s | %-34s | %s\n", "request", "b/tri", "SwingWrapper",
              "quadric decimation + Draco (best q)", "auto", "L2 ratio to the reference");
  std::printf("%8s %6s | %6s %6s %9s %9s | %6s %6s %3s %9s %9s | %6s %-17s %9s | %5s %5s\n",
              "bytes", "in", "bytes", "tris", "L2 %", "Haus %", "bytes", "tris", "q", "L2 %",
              "Haus %", "bytes", "modes", "L2 %", "SW", "auto");
  for (const Row& r : rows) {
    std::printf("%8zu %6.3f | ", r.requested,
                8.0 * static_cast<double>(r.requested) / static_cast<double>(mesh.num_triangles()));
    if (r.sw_ok) {
      const MeasuredMesh& m = r.sw.measured;
      std::printf("%6zu %6zu %9.4f %9.4f | ", m.bytes, m.triangles, m.l2_pct, m.hausdorff_pct);
    } else {
      std::printf("%-36s | ", "failed");
    }
    if (r.base_ok) {
      const MeasuredMesh& m = r.base.measured;
      std::printf("%6zu %6zu %3d %9.4f %9.4f | ", m.bytes, m.triangles, r.base.quantization_bits,
                  m.l2_pct, m.hausdorff_pct);
    } else {
      std::printf("%-40s | ", "failed");
    }
    if (r.auto_ok) {
      const MeasuredMesh& m = r.mixed.measured;
      std::printf("%6zu %-17s %9.4f | ", m.bytes, r.mixed.modes.c_str(), m.l2_pct);
    } else {
      std::printf("%-34s | ", "failed");
    }
    const auto ratio = [&](bool ok, const MeasuredMesh& m) {
      if (ok && r.base_ok) {
        std::printf("%5.2f ", m.l2_pct / r.base.measured.l2_pct);
      } else {
        std::printf("%5s ", "");
      }
    };
    ratio(r.sw_ok, r.sw.measured);
    ratio(r.auto_ok, r.mixed.measured);
    std::printf("\n");
  }
  for (const Row& r : rows) {
    if (!r.sw_ok) std::printf("%zu B, SwingWrapper: %s\n", r.requested, r.sw_error.c_str());
    if (!r.base_ok) std::printf("%zu B, baseline: %s\n", r.requested, r.base_error.c_str());
    if (!r.auto_ok) std::printf("%zu B, auto: %s\n", r.requested, r.auto_error.c_str());
  }
}

void run_compare(const CompareArgs& args) {
  const Stopwatch total;
  Result<IndexedMesh> mesh = load_input(args.input, args.repair, !args.no_weld, args.json);
  if (!mesh) return fail(mesh.status().message());
  std::vector<Row> rows;
  for (size_t size : args.sizes) {
    Row row;
    row.requested = size;
    // Auto encodes the retiling of a one-part mesh as one of its candidates: that is the
    // SwingWrapper column then.
    Result<MixedMeasured> mixed = mixed_at_size(*mesh, size);
    row.auto_ok = mixed.is_ok();
    if (mixed) row.mixed = *mixed;
    if (!mixed) row.auto_error = mixed.status().message();
    Result<SwingWrapperMeasured> sw = mixed && mixed->retiled
                                          ? Result<SwingWrapperMeasured>(*mixed->retiled)
                                          : swingwrapper_at_size(*mesh, size, {});
    row.sw_ok = sw.is_ok();
    if (sw) row.sw = *sw;
    if (!sw) row.sw_error = sw.status().message();
    Result<BaselineResult> base = baseline_at_budget(*mesh, size);
    row.base_ok = base.is_ok();
    if (base) row.base = *base;
    if (!base) row.base_error = base.status().message();
    if (!args.json) {
      std::fprintf(stderr, "  %zu bytes done (%.1f s)\n", size, total.seconds());
    }
    rows.push_back(row);
  }
  if (!args.csv.empty()) {
    const std::string text = csv_text(rows);
    Status written = write_file_atomic(args.csv, std::vector<uint8_t>(text.begin(), text.end()));
    if (!written.is_ok()) return fail(written.message());
  }
  if (!args.plot.empty()) {
    Status plotted = write_plot(args.plot, args.input, rows);
    if (!plotted.is_ok()) return fail(plotted.message());
  }
  if (args.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const Row& r : rows) list.push_back(row_json(r, mesh->num_triangles()));
    print_json({{"input", args.input},
                {"input_triangles", mesh->num_triangles()},
                {"rows", list},
                {"timings", {{"total_seconds", total.seconds()}}}});
    return;
  }
  print_table(args, *mesh, rows);
}

void setup_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "SwingWrapper against quadric decimation + Draco at equal file sizes");
  cmd->add_option("input", args->input, "Input mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  cmd->add_option("--sizes", args->sizes, "Byte budgets, comma separated")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cmd->add_option("--csv", args->csv, "Also write the table as CSV");
  cmd->add_option("--plot", args->plot, "Also write a rate-distortion plot (PNG, gnuplot)");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--repair", args->repair, "Repair non-manifold input");
  add_no_weld_flag(cmd, &args->no_weld);
  cmd->callback([args]() { run_compare(*args); });
}

}  // namespace

SWW_REGISTER_COMMAND("compare", setup_compare);

}  // namespace sww::cli
