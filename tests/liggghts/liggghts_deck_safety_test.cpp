// No scene path reaches LIGGGHTS's command language: a deck written for a scene whose path holds a
// line break, '&', '$', '#' and quotes has the same commands as one written for a plain path.
// LIGGGHTS's input reading (as LAMMPS's) is modelled here as it is documented: a line ending in '&'
// continues on the next, '#' outside quotes starts a comment, and every other line is a command.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/families/registry.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/liggghts/liggghts_deck.hpp"
#include "experiments/liggghts/liggghts_probes.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

// The commands of a deck, each as LIGGGHTS would read it.
std::vector<std::string> commands(const std::string& deck) {
  std::vector<std::string> out;
  std::string joined, line;
  for (std::size_t i = 0; i <= deck.size(); ++i) {
    if (i < deck.size() && deck[i] != '\n') {
      line += deck[i];
      continue;
    }
    if (!line.empty() && line.back() == '&') {
      joined += line.substr(0, line.size() - 1);
      line.clear();
      continue;
    }
    joined += line;
    line.clear();
    // Strip the comment: '#' outside single or double quotes.
    std::string command;
    char quote = 0;
    for (char c : joined) {
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#') {
        break;
      }
      command += c;
    }
    joined.clear();
    const auto first = command.find_first_not_of(" \t");
    if (first != std::string::npos) out.push_back(command.substr(first));
  }
  return out;
}

Packing smallPacking() {
  Packing p;
  p.half_width_m = 2e-3;
  for (int i = 0; i < 3; ++i) p.grains.push_back({circleKind(), 0.9e-3, -1e-3 + i * 0.95e-3, 0.45e-3, 0.0});
  return p;
}

TEST(LiggghtsDeckSafety, AHostileScenePathAddsNoCommand) {
  ColumnScene plain = test::smallColumnScene(3, 1.0);
  plain.engine.file = "/home/user/scenes/column.toml";
  ColumnScene hostile = plain;
  hostile.engine.file = "/tmp/s\nshell touch PWNED\n# \"quoted' $x ${y} & &\nrun 1 &\n#.toml";
  const LiggghtsRunSpec spec{1e-6, 1e-3, 100};
  const std::vector<std::string> expected = commands(liggghtsCollapseDeck(plain, smallPacking(), spec, "grains.data"));
  const std::string deck = liggghtsCollapseDeck(hostile, smallPacking(), spec, "grains.data");
  EXPECT_EQ(commands(deck), expected) << deck;
  for (const std::string& c : commands(deck)) EXPECT_EQ(c.find("PWNED"), std::string::npos) << c;
  // The probes' decks too.
  const std::vector<LiggghtsProbe> plain_probes = liggghtsProbes(plain), hostile_probes = liggghtsProbes(hostile);
  ASSERT_EQ(plain_probes.size(), hostile_probes.size());
  for (std::size_t i = 0; i < plain_probes.size(); ++i)
    EXPECT_EQ(commands(hostile_probes[i].deck), commands(plain_probes[i].deck)) << hostile_probes[i].deck;
}

TEST(LiggghtsDeckSafety, FileNamesAreOneWordOrRefused) {
  EXPECT_NO_THROW(checkLiggghtsFileName("grains.data"));
  for (const char* bad : {"", "a b.data", "x\nshell ls", "$x.data", "-in", "a&", "../grains.data", "a#b"})
    EXPECT_THROW(checkLiggghtsFileName(bad), std::invalid_argument) << bad;
  const ColumnScene s = test::smallColumnScene(3, 1.0);
  EXPECT_THROW(liggghtsCollapseDeck(s, smallPacking(), {1e-6, 1e-3, 100}, "grains data\nshell ls"), std::invalid_argument);
}

}  // namespace
}  // namespace gc
