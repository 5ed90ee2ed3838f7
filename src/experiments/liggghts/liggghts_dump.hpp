// Reading the frames of a LIGGGHTS custom dump (text: ITEM: TIMESTEP, ITEM: NUMBER OF ATOMS,
// ITEM: BOX BOUNDS, ITEM: ATOMS <columns>, one line per atom), as liggghtsCollapseDeck writes it:
// the columns id x z vx vz omegay radius, in any order, others ignored.
#pragma once

#include <string>
#include <vector>

namespace gc {

/// One frame, its grains in id order (id 1 first), in this tool's plane: LIGGGHTS's (x, z) is
/// (x, y) here, and the angular velocity about this tool's z axis is -omegay (liggghts_deck.hpp).
struct LiggghtsFrame {
  long long step = 0;
  std::vector<double> x_m, y_m, vx_m_s, vy_m_s, omega_rad_s, radius_m;
  std::size_t size() const { return x_m.size(); }
};

/// Every frame of `path`. Throws std::runtime_error naming the file and the line for a truncated
/// frame, a missing column, a number that is not one, or a frame whose ids are not 1 ... N (a
/// grain LIGGGHTS lost beyond its box is named).
std::vector<LiggghtsFrame> readLiggghtsDump(const std::string& path);

}  // namespace gc
