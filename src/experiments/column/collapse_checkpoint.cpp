#include "experiments/column/collapse_checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "experiments/column/scene_fingerprint.hpp"
#include "output/csv_writer.hpp"
#include "output/output_folder.hpp"
#include "output/version.hpp"
#include "output/whole_file.hpp"
#include "scene/table_reader.hpp"

namespace gc {

namespace {

// 2: the body ends with its checksum (checksummed, below).
constexpr const char* kFormat = "granular_collapse checkpoint 2";
// A checkpoint holds a world's arrays and, with a movie, its frames: far below this. A larger file
// is not one of ours.
constexpr long long kMaxCheckpointBytes = 64LL << 30;

std::string build() { return toolVersion() + " (" + gitRevision() + ")"; }

// FNV-1a 64 of the released grains' poses and masses: the same packing gives the same hash.
std::uint64_t packingHash(const World& w) {
  std::uint64_t h = 1469598103934665603ULL;
  const GrainStore& g = w.grains();
  for (const std::vector<double>* v : {&g.x_m, &g.y_m, &g.angle_rad, &g.mass_kg})
    for (double x : *v) {
      unsigned char bytes[sizeof x];
      std::memcpy(bytes, &x, sizeof x);
      for (unsigned char b : bytes) {
        h ^= b;
        h *= 1099511628211ULL;
      }
    }
  return h;
}

std::string path(const std::string& dir) { return dir + "/" + kCheckpointFile; }

// FNV-1a 64 of a checkpoint's body, written as its last 8 bytes: a byte changed on the disk, by a
// bad sector or a hand, is found before any of it is believed (a changed pair kind or array length
// would otherwise restore another world, or one that indexes outside its arrays).
std::uint64_t checksum(const char* bytes, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(bytes[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

// The format line and the build that wrote it: another build's steps may differ.
void checkFormatAndBuild(StateReader& r) {
  r.expectTag(kFormat);
  const std::string made_by = r.getString();
  if (made_by != build())
    throw StateError(r.source() + ": written by granular_collapse " + made_by + "; this is " + build() +
                     ", whose steps may differ: resume it with the build that wrote it, or run it again");
}

}  // namespace

bool hasCheckpoint(const std::string& dir) {
  struct stat st;
  return ::lstat(path(dir).c_str(), &st) == 0;
}

void writeCheckpointHeader(StateWriter& w, const ColumnScene& scene, const World& released, const std::string& note) {
  w.tag(kFormat);
  w.putString(build());
  w.putString(sceneDescription(scene, FingerprintScope::Collapse));
  w.put<std::uint64_t>(packingHash(released));
  w.putString(note);
}

void checkCheckpointHeader(StateReader& r, const ColumnScene& scene, const World& released) {
  checkFormatAndBuild(r);
  const std::string inputs = r.getString();
  const std::string now = sceneDescription(scene, FingerprintScope::Collapse);
  if (inputs != now) {
    // The first input that differs, for the message.
    std::size_t at = 0;
    while (at < inputs.size() && at < now.size() && inputs[at] == now[at]) ++at;
    const std::size_t line = inputs.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t from = line == std::string::npos ? 0 : line + 1;
    throw SceneError("the checkpoint was made from other inputs (first difference: '" +
                     inputs.substr(from, inputs.find('\n', from) - from) + "' then, '" +
                     now.substr(from, now.find('\n', from) - from) + "' now): run it again from the start");
  }
  if (r.get<std::uint64_t>() != packingHash(released))
    throw SceneError("the checkpoint was made from another packing: run it again from the start");
  r.getString();  // the command's note
}

void writeCheckpoint(const std::string& dir, const StateWriter& w) {
  // On disk before it replaces the previous checkpoint: a crash then leaves one of the two whole.
  std::string bytes = w.bytes();
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  writeFileAtomically(path(dir), bytes, FileSync::ToDisk);
}

StateReader readCheckpoint(const std::string& dir) {
  const std::string p = path(dir);
  std::string bytes;
  const std::string why = readWholeFile(p, kMaxCheckpointBytes, "checkpoint", &bytes);
  if (!why.empty()) throw SceneError("cannot read the checkpoint " + p + ": " + why);
  std::uint64_t stored = 0;
  if (bytes.size() >= sizeof stored) std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (bytes.size() < sizeof stored || stored != checksum(bytes.data(), bytes.size() - sizeof stored))
    throw StateError(p + ": not a checkpoint this build can resume: its checksum does not match its contents "
                         "(the file was cut short, changed or damaged after it was written); run it again from the "
                         "start");
  bytes.resize(bytes.size() - sizeof stored);
  return StateReader(std::move(bytes), p);
}

std::string checkpointNote(const std::string& dir) {
  StateReader r = readCheckpoint(dir);
  checkFormatAndBuild(r);
  r.getString();  // the inputs, checked by checkCheckpointHeader
  r.get<std::uint64_t>();
  return r.getString();
}

void removeCheckpoint(const std::string& dir) {
  const std::string p = path(dir);
  struct stat st;
  if (::lstat(p.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode) || !ledgerLists(p)) return;  // not provably ours: left alone
  ::unlink(p.c_str());
}

}  // namespace gc
