// Every key a column scene's readers declare is an input of the run's fingerprint (so that a
// resumed study never takes a run made with another value for its own), or is named below as a
// setting that cannot change what a collapse computes. The keys come from the readers themselves
// (KeyRecord), not from a list kept here: a key added to a reader and left out of
// scene_fingerprint.cpp fails this test until it is fingerprinted or named below with its reason.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"
#include "experiments/column/scene_fingerprint.hpp"
#include "scene/table_reader.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

// (table, key): why the key is not an input of a collapse's results.
const std::map<std::pair<std::string, std::string>, const char*> kNotInputs = {
    {{"simulation", "threads"}, "results are bit-identical for any thread count (tests/engine/thread_count_test.cpp)"},
    {{"simulation", "duration_s"}, "a column run ends by max_tau or rest, not by the engine's duration"},
    {{"simulation", "output_interval_s"}, "a column run samples every output_interval_tau"},
    {{"simulation", "allow_initial_overlap"}, "a column's grains come from its packing, which the preparation checks"},
    {{"column", "max_aspect_ratio"}, "a bound the scene's own a is checked against; it changes no run"},
    {{"run", "checkpoint_interval_s"}, "when a checkpoint is written; a resumed run is byte-identical"},
    {{"output", "pictures"}, "pictures only"},
    {{"output", "picture_frame"}, "pictures only"},
    {{"output", "progress"}, "terminal lines only"},
    {{"output", "paraview"}, "ParaView files only"},
    {{"output", "paraview_interval_tau"}, "ParaView files only"},
    {{"output", "movie"}, "the movie only"},
    {{"output", "movie_interval_tau"}, "the movie only"},
};

// The scene with every key its readers declared written out, one of them given `changed`.
std::string sceneText(const std::vector<KeyDeclaration>& keys, const KeyDeclaration* which, const std::string& changed) {
  std::string top, tables;
  std::map<std::string, std::string> body;
  std::vector<std::string> order;
  for (const KeyDeclaration& k : keys) {
    const std::string line = k.key + " = " + (&k == which ? changed : k.value_toml) + "\n";
    if (k.table.empty()) {
      top += line;
      continue;
    }
    if (!body.count(k.table)) order.push_back(k.table);
    body[k.table] += line;
  }
  for (const std::string& t : order) tables += "[" + t + "]\n" + body[t];
  return top + tables;
}

// Other values the reader allows, as TOML, nearest first.
std::vector<std::string> otherValues(const KeyDeclaration& k) {
  std::vector<std::string> out;
  auto number = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    std::string t = s.str();
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
  };
  switch (k.kind) {
    case KeyDeclaration::Kind::Number:
    case KeyDeclaration::Kind::Numbers: {
      const double v = k.kind == KeyDeclaration::Kind::Number ? k.number : (k.numbers.empty() ? 0.5 : k.numbers.back());
      std::vector<double> tries = {v * 1.25, v * 0.8, v + 1, v + 0.1, 0.5, 1e-3};
      if (k.range.hi < 1e299) tries.push_back(0.5 * (k.range.lo + k.range.hi));
      for (double t : tries) {
        if (t == v || !k.range.contains(t)) continue;
        if (k.kind == KeyDeclaration::Kind::Number) {
          out.push_back(number(t));
        } else {
          std::string list = "[";
          for (double x : k.numbers) list += number(x) + ", ";
          out.push_back(list + number(t) + "]");  // one more value
        }
      }
      break;
    }
    case KeyDeclaration::Kind::Integer:
      for (long long t : {static_cast<long long>(k.number) + 1, static_cast<long long>(k.number) - 1, k.lo, k.hi})
        if (t != static_cast<long long>(k.number) && t >= k.lo && t <= k.hi) out.push_back(std::to_string(t));
      break;
    case KeyDeclaration::Kind::Flag:
      out.push_back(k.number != 0 ? "false" : "true");
      break;
    case KeyDeclaration::Kind::Choice:
      for (const std::string& a : k.allowed)
        if ("\"" + a + "\"" != k.value_toml) out.push_back("\"" + a + "\"");
      break;
    case KeyDeclaration::Kind::Text:
      break;  // free text (a packing file's path): no other value is known to be valid
  }
  return out;
}

// For every key: the scenes in which changing it moved the fingerprint, and those in which it did
// not (a key can matter only with another: pour_height_ratio with preparation = "random").
struct Checked {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> moved, stayed;
  std::set<std::pair<std::string, std::string>> untried;
};

// Loads `text`, then each key changed in turn, and compares the fingerprints.
void checkScene(const std::string& base_text, const std::string& dir, const std::string& label, Checked& c) {
  std::vector<KeyDeclaration> keys;
  std::string reference;
  {
    KeyRecord record;
    const ColumnScene s = loadColumnScene(test::writeFile(dir + "/" + label + ".toml", base_text));
    keys = record.keys();
    reference = sceneFingerprint(s, FingerprintScope::Collapse);
  }
  // Written out in full, the scene is the same run.
  const std::string full = sceneText(keys, nullptr, "");
  EXPECT_EQ(sceneFingerprint(loadColumnScene(test::writeFile(dir + "/" + label + "_full.toml", full)),
                             FingerprintScope::Collapse),
            reference)
      << label << ": every key written with the value its reader resolved\n" << full;
  for (const KeyDeclaration& k : keys) {
    const std::pair<std::string, std::string> id{k.table, k.key};
    bool tried = false;
    for (const std::string& v : otherValues(k)) {
      ColumnScene changed;
      try {
        changed = loadColumnScene(test::writeFile(dir + "/" + label + "_changed.toml", sceneText(keys, &k, v)));
      } catch (const SceneError&) {
        continue;  // valid alone, not with the rest of this scene: the next value
      }
      tried = true;
      const std::string what = label + " (" + k.value_toml + " -> " + v + ")";
      (sceneFingerprint(changed, FingerprintScope::Collapse) != reference ? c.moved : c.stayed)[id].push_back(what);
      break;
    }
    if (!tried) c.untried.insert(id);
  }
}

TEST(SceneKeys, EveryKeyTheReadersDeclareChangesTheFingerprintOrIsNamedAnOutputSetting) {
  const std::string dir = test::tempDir();
  const std::string root = GC_SOURCE_DIR;
  const std::string default_column = test::readFile(root + "/scenarios/scenes/default_column.toml");
  ASSERT_FALSE(default_column.empty());
  // The default column, then scenes that make the readers ask for their conditional keys: a random
  // pour (pour_height_ratio), frozen resting grains, capsules (elongation), glued disks (spheres),
  // rolling resistance (the rolling law, which the contact leaves out without rolling friction).
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {"default", default_column},
      {"random_frozen", "[simulation]\nfreeze_resting = true\n[column]\ngrains = 200\npreparation = \"random\"\n"},
      {"capsules", "[column]\ngrains = 200\nshape = \"capsule\"\nelongation = 2.0\n"},
      {"glued", "[column]\ngrains = 200\nshape = \"glued\"\nspheres = 3\n"},
      {"rolling", "[material]\nrolling_friction = 0.1\n[contact]\nrolling = \"elastic_plastic\"\n[column]\ngrains = 200\n"},
  };
  Checked c;
  for (const auto& [label, text] : scenes) checkScene(text, dir, label, c);
  std::set<std::pair<std::string, std::string>> declared;
  for (const auto& [id, where] : c.moved) declared.insert(id);
  for (const auto& [id, where] : c.stayed) declared.insert(id);
  for (const auto& id : declared) {
    const std::string name = "[" + id.first + "] " + id.second;
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for (const std::string& x : v) s += (s.empty() ? "" : "; ") + x;
      return s;
    };
    if (kNotInputs.count(id)) {
      EXPECT_FALSE(c.moved.count(id)) << name << " changed the fingerprint in " << list(c.moved[id])
                                      << ", yet it is named a setting that cannot change the results ("
                                      << kNotInputs.at(id) << ")";
    } else {
      EXPECT_TRUE(c.moved.count(id)) << name << " left the fingerprint as it was in every scene (" << list(c.stayed[id])
                                     << "): a resumed study would take a run made with another value for done";
    }
  }
  for (const auto& id : c.untried) {
    if (!declared.count(id)) {
      EXPECT_EQ(id.second, "packing_file") << "[" << id.first << "] " << id.second << ": no other valid value to try";
    }
  }
  EXPECT_GE(declared.size() - kNotInputs.size(), 40u) << "the keys that are inputs, over the scenes";
  for (const auto& [id, why] : kNotInputs)
    EXPECT_TRUE(declared.count(id)) << "[" << id.first << "] " << id.second << " is named here but no reader declared it";
}

}  // namespace
}  // namespace gc
