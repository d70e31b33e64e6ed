// compare_csv REFERENCE.csv TEST.csv REL_TOL [ABS_TOL]: compares the columns the two CSVs share
// (by header name), row by row. A column passes when max |test - ref| <= REL_TOL * max |ref| +
// ABS_TOL. Prints one line per column (max deviation, scale); exit 0 when all pass, 1 otherwise,
// 2 for unreadable or mismatched files (row counts, t_s).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

bool Read(const char* path, Table& t) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  t.names = Split(line);
  t.columns.assign(t.names.size(), {});
  while (std::getline(in, line)) {
    const auto cells = Split(line);
    if (cells.size() != t.names.size()) return false;
    for (std::size_t i = 0; i < cells.size(); ++i)
      t.columns[i].push_back(std::atof(cells[i].c_str()));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: compare_csv REFERENCE.csv TEST.csv REL_TOL [ABS_TOL]\n");
    return 2;
  }
  Table ref, test;
  if (!Read(argv[1], ref) || !Read(argv[2], test)) {
    std::fprintf(stderr, "compare_csv: cannot read %s or %s\n", argv[1], argv[2]);
    return 2;
  }
  const double rel_tol = std::atof(argv[3]);
  const double abs_tol = argc == 5 ? std::atof(argv[4]) : 0.0;
  std::map<std::string, std::size_t> ref_index;
  for (std::size_t i = 0; i < ref.names.size(); ++i) ref_index[ref.names[i]] = i;
  const std::size_t rows = test.columns.empty() ? 0 : test.columns[0].size();
  if (ref.columns.empty() || ref.columns[0].size() != rows) {
    std::fprintf(stderr, "compare_csv: %zu reference rows, %zu test rows\n",
                 ref.columns.empty() ? 0 : ref.columns[0].size(), rows);
    return 2;
  }
  bool ok = true;
  int compared = 0;
  std::printf("%-20s %14s %14s %14s %s\n", "column", "max_abs_dev", "max_abs_ref", "allowed", "");
  for (std::size_t j = 0; j < test.names.size(); ++j) {
    const auto it = ref_index.find(test.names[j]);
    if (it == ref_index.end()) continue;
    const auto& a = ref.columns[it->second];
    const auto& b = test.columns[j];
    double dev = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < rows; ++i) {
      dev = std::max(dev, std::abs(a[i] - b[i]));
      scale = std::max(scale, std::abs(a[i]));
    }
    const double allowed = rel_tol * scale + abs_tol;
    const bool pass = dev <= allowed;
    ok = ok && pass;
    ++compared;
    std::printf("%-20s %14.6e %14.6e %14.6e %s\n", test.names[j].c_str(), dev, scale, allowed,
                pass ? "ok" : "FAIL");
  }
  if (compared == 0) {
    std::fprintf(stderr, "compare_csv: no common columns\n");
    return 2;
  }
  std::printf("compare_csv: %d columns, %zu rows: %s\n", compared, rows, ok ? "pass" : "FAIL");
  return ok ? 0 : 1;
}
