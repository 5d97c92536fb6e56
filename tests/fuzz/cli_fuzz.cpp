// Fuzzes the `rumex` command line in process (rumex::cli::run_rumex): the
// input, split at whitespace, is the argument vector after "rumex". It runs in
// a fresh temporary folder holding a three-weed field (CSV and GeoJSON) and a
// tour of it, so whatever command parses, plans tiny; a drive is capped at
// 0.5 s of simulated time unless the input sets --max-time itself. run_rumex
// must turn every problem into an exit code: an escaped exception, a crash, a
// hang (libFuzzer's -timeout) or a non-zero exit without one line on stderr
// is a finding.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "rumex_cli.hpp"

namespace {

constexpr std::size_t kMaxWords = 64;

const char kFieldCsv[] = "x,y\n0,0\n2,0\n1,2\n";
const char kTourCsv[] = "index,x,y,heading\n0,0,0,0\n1,2,0,1.5707963\n2,1,2,3.1415927\n";
const char kFieldGeojson[] =
    R"({"type":"FeatureCollection","features":[)"
    R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[10.05,54.3]}},)"
    R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[10.05003,54.3]}},)"
    R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[10.05001,54.30002]}}]})";

// Words of the input. A word that could name a path outside the temporary
// folder (a '/' or "..") becomes "out": the fuzzer must not write elsewhere.
std::vector<std::string> words_of(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (word.empty()) return;
    if (word.find('/') != std::string::npos || word.find("..") != std::string::npos) word = "out";
    if (words.size() < kMaxWords) words.push_back(word);
    word.clear();
  };
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0') flush();
    else word += c;
  }
  flush();
  return words;
}

bool sets_max_time(const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(), [](const std::string& w) { return w.rfind("--max-time", 0) == 0; });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words = words_of(data, size);
  if (!words.empty() && (words[0] == "run" || words[0] == "simulate") && !sets_max_time(words)) {
    words.push_back("--max-time");
    words.push_back("0.5");
  }
  const rumex::fuzz::TempFolder folder;
  folder.write("field.csv", kFieldCsv);
  folder.write("tour.csv", kTourCsv);
  folder.write("field.geojson", kFieldGeojson);

  std::vector<const char*> argv{"rumex"};
  for (const auto& w : words) argv.push_back(w.c_str());
  std::ostringstream out, err;
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(folder.path());
  int code = 0;
  try {
    code = rumex::cli::run_rumex(static_cast<int>(argv.size()), argv.data(), out, err);
  } catch (const std::exception& e) {
    rumex::fuzz::finding(std::string("an exception escaped run_rumex: ") + e.what());
  } catch (...) {
    rumex::fuzz::finding("an exception that is not a std::exception escaped run_rumex");
  }
  std::filesystem::current_path(previous);

  // 0: done; 3: a run that missed a weed (expected with the 0.5 s cap).
  const std::string message = err.str();
  if (code != 0 && code != 3 &&
      (message.empty() || message.back() != '\n' || std::count(message.begin(), message.end(), '\n') != 1))
    rumex::fuzz::finding("exit " + std::to_string(code) + " without exactly one line on stderr: " + message);
  return 0;
}
