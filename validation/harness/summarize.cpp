// Collects results/validation/<case>.csv into summary.csv, prints the table and
// the pass / fail / info counts, and exits non-zero when any row failed, a row's
// status is not PASS / FAIL / INFO, or a case wrote no file. INFO rows count
// neither way: they are measured numbers with no pass/fail meaning.
#include "csv_reader.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "summary.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: summarize_validation DIR [CASE...]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::vector<std::string> cases(argv + 2, argv + argc);
  if (cases.empty())
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".csv" && e.path().stem() != "summary") cases.push_back(e.path().stem().string());
  std::ofstream out(dir / "summary.csv");
  out << "case,quantity,value,reference,error,tolerance,order,wall_seconds,status\n";
  int passed = 0, failed = 0, info = 0, rows = 0;
  std::printf("%-22s %-44s %12s %12s %10s %10s %7s %9s %s\n", "case", "quantity", "value", "reference", "error",
              "tolerance", "order", "wall[s]", "status");
  for (const auto& c : cases) {
    const auto path = dir / (c + ".csv");
    if (!std::filesystem::exists(path)) {
      std::printf("%-22s %-44s %s\n", c.c_str(), "(no result file: the case did not finish)", "FAIL");
      ++failed;
      continue;
    }
    io::CSVReader<9, io::trim_chars<' '>, io::no_quote_escape<','>> in(path.string());
    in.read_header(io::ignore_extra_column, "case", "quantity", "value", "reference", "error", "tolerance", "order",
                   "wall_seconds", "status");
    std::string k, q, v, r, e, t, o, w, s;
    while (in.read_row(k, q, v, r, e, t, o, w, s)) {
      out << k << ',' << q << ',' << v << ',' << r << ',' << e << ',' << t << ',' << o << ',' << w << ',' << s << '\n';
      std::printf("%-22s %-44s %12s %12s %10s %10s %7s %9s %s\n", k.c_str(), q.c_str(), v.c_str(), r.c_str(), e.c_str(),
                  t.c_str(), o.c_str(), w.c_str(), s.c_str());
      ++rows;
      const auto status = biofsi::validation::parse_status(s);
      if (!status) {
        std::printf("%-22s %-44s %s\n", k.c_str(), "(status above is not PASS, FAIL or INFO)", "FAIL");
        ++failed;
      } else if (*status == biofsi::validation::Status::pass) {
        ++passed;
      } else if (*status == biofsi::validation::Status::info) {
        ++info;
      } else {
        ++failed;
      }
    }
  }
  // A missing case file is a failure without a row, so pass + fail + info can exceed rows.
  std::printf("\n%d rows: %d pass, %d fail, %d info -> %s\n", rows, passed, failed, info,
              (dir / "summary.csv").c_str());
  return failed ? 1 : 0;
}
