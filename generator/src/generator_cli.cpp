// rumex-gen: writes the C of one model, or of all, into a folder.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "rumex/gen/model_catalog.hpp"
#include "rumex/gen/nlp.hpp"

namespace rumex::gen {
namespace {

constexpr const char* kUsage =
    "usage: rumex-gen MODEL --out DIR    write MODEL's C module and rumex_nlp.h into DIR\n"
    "       rumex-gen --all --out DIR    write every model (what generated/ holds)\n"
    "       rumex-gen --list             list the models\n";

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
    for (EmittedFile& f : model.emit()) files.push_back(std::move(f));
  return files;
}

int run_generator_cli(int argc, const char* const* argv, const ModelCatalog& catalog) {
  std::string model, out_dir;
  bool all = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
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
      files = it->emit();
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
