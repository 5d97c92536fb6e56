// rumex-gen: writes the C of one model, or of all, into a folder.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "rumex/gen/model_catalog.hpp"
#include "rumex/gen/nlp.hpp"

namespace rumex::gen {
namespace {

constexpr const char* kUsage =
    "usage: rumex-gen MODEL [--horizon N] [--dt DT] [--name NAME] --out DIR\n"
    "                                    write MODEL's C module and rumex_nlp.h into DIR\n"
    "       rumex-gen --all --out DIR    write every model (what generated/ holds)\n"
    "       rumex-gen --list             list the models\n"
    "  --horizon N   intervals of the prediction (1-500; the model's own if not given)\n"
    "  --dt DT       seconds per interval (0 < DT <= 10)\n"
    "  --name NAME   the module's C name: NAME_nlp.h, NAME_nlp.c and `const rumex_nlp NAME_nlp`\n"
    "                (a C identifier; default the model's name)\n";

// `text` as a number if all of it is one, else NaN.
double entire_text_as_number(const std::string& text) {
  std::size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return NAN;
}

int parse_horizon(const std::string& text) {
  const double value = entire_text_as_number(text);
  if (!(value >= 1.0 && value <= 500.0) || value != std::floor(value))
    throw std::invalid_argument("--horizon must be a whole number from 1 to 500, got '" + text.substr(0, 40) + "'");
  return static_cast<int>(value);
}

double parse_dt(const std::string& text) {
  const double value = entire_text_as_number(text);
  if (!(value > 0.0 && value <= 10.0))
    throw std::invalid_argument("--dt must be a number of seconds in (0, 10], got '" + text.substr(0, 40) + "'");
  return value;
}

std::string parse_name(const std::string& text) {
  const auto identifier_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (text.empty() || text.size() > 64 || std::isdigit(static_cast<unsigned char>(text[0])) ||
      !std::all_of(text.begin(), text.end(), identifier_char))
    throw std::invalid_argument("--name must be a C identifier of at most 64 letters, digits and _, got '" +
                                text.substr(0, 40) + "'");
  return text;
}

void write_atomically(const std::filesystem::path& dir, const EmittedFile& file) {
  const auto target = dir / file.name;
  const auto temporary = dir / (file.name + ".tmp");
  {
    std::ofstream out(temporary, std::ios::binary);
    out << file.text;
    if (!out.flush()) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, target);
}

}  // namespace

std::vector<EmittedFile> emit_catalog(const ModelCatalog& catalog) {
  std::vector<EmittedFile> files{abi_header()};
  for (const ModelEntry& model : catalog)
    for (EmittedFile& f : model.emit({})) files.push_back(std::move(f));
  return files;
}

int run_generator_cli(int argc, const char* const* argv, const ModelCatalog& catalog) {
  std::string model, out_dir;
  bool all = false;
  GenerationSettings settings;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--horizon" || arg == "--dt" || arg == "--name") {
      if (++i == argc) {
        std::cerr << "rumex-gen: " << arg << " needs a value\n" << kUsage;
        return 2;
      }
      try {
        if (arg == "--horizon") settings.horizon = parse_horizon(argv[i]);
        else if (arg == "--dt") settings.dt_s = parse_dt(argv[i]);
        else settings.name = parse_name(argv[i]);
      } catch (const std::invalid_argument& e) {
        std::cerr << "rumex-gen: " << e.what() << "\n";
        return 2;
      }
    } else if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--list") {
      for (const ModelEntry& m : catalog) std::cout << fmt::format("{:<24} {}\n", m.name, m.description);
      return 0;
    } else if (arg == "--all") {
      all = true;
    } else if (arg == "--out") {
      if (++i == argc) {
        std::cerr << "rumex-gen: --out needs a folder\n" << kUsage;
        return 2;
      }
      out_dir = argv[i];
    } else if (arg.starts_with("-")) {
      std::cerr << "rumex-gen: unknown option " << arg << "\n" << kUsage;
      return 2;
    } else if (!model.empty()) {
      std::cerr << "rumex-gen: give one model, not '" << model << "' and '" << arg << "'\n";
      return 2;
    } else {
      model = arg;
    }
  }
  if (out_dir.empty() || (model.empty() == !all)) {
    std::cerr << "rumex-gen: say which model (or --all) and --out DIR\n" << kUsage;
    return 2;
  }
  const bool any_setting = settings.horizon || settings.dt_s || settings.name;
  if (all && any_setting) {
    std::cerr << "rumex-gen: --horizon, --dt and --name apply to one model, not to --all\n";
    return 2;
  }

  try {
    std::vector<EmittedFile> files;
    if (all) {
      files = emit_catalog(catalog);
    } else {
      const auto it = std::find_if(catalog.begin(), catalog.end(), [&](const ModelEntry& m) { return m.name == model; });
      if (it == catalog.end()) {
        std::cerr << "rumex-gen: unknown model '" << model << "' (rumex-gen --list shows the models)\n";
        return 2;
      }
      if (any_setting && !it->takes_settings) {
        std::cerr << "rumex-gen: model '" << model << "' takes no --horizon, --dt or --name (not an optimal-control "
                     "problem)\n";
        return 2;
      }
      files = it->emit(settings);
      files.insert(files.begin(), abi_header());
    }
    std::filesystem::create_directories(out_dir);
    for (const EmittedFile& f : files) write_atomically(out_dir, f);
    for (const EmittedFile& f : files) std::cout << (std::filesystem::path(out_dir) / f.name).string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "rumex-gen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace rumex::gen
