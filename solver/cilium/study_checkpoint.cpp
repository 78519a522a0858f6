#include "cilium/study_checkpoint.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/format.hpp"
#include "io/atomic_file.hpp"

namespace biofsi::cilium {

void save_checkpoint(const std::filesystem::path& dir, const StudyChannels& channels, const StudyProgress& now) {
  channels.channel.save(dir / "cilium");
  if (channels.reference) channels.reference->save(dir / "reference");
  io::write_file_atomically(dir / "study.txt", [&](std::ostream& out) {
    out << now.periods << ' ' << now.sample << ' ' << now.deflection.size() << '\n';
    for (double d : now.deflection) out << core::exact_number(d) << '\n';
  });
}

StudyProgress load_checkpoint(const std::filesystem::path& dir, StudyChannels& channels) {
  const auto file = dir / "study.txt";
  std::ifstream in(file);
  StudyProgress c;
  std::size_t n = 0;
  if (!(in >> c.periods >> c.sample >> n)) throw std::runtime_error("resume: no readable checkpoint " + file.string());
  c.deflection.resize(n);
  for (double& d : c.deflection)
    if (!(in >> d)) throw std::runtime_error("resume: truncated " + file.string());
  channels.channel.load(dir / "cilium");
  if (channels.reference) channels.reference->load(dir / "reference");
  return c;
}

void truncate_series(const std::filesystem::path& file, int cycles) {
  std::ifstream in(file);
  std::string line, kept;
  std::getline(in, line);
  kept = line + '\n';
  while (std::getline(in, line))
    if (std::stod(line.substr(0, line.find(','))) < cycles) kept += line + '\n';
  in.close();
  std::ofstream(file, std::ios::trunc) << kept;
}

}  // namespace biofsi::cilium
