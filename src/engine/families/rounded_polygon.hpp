// A rounded polygon: a convex core polygon swept by a disk of radius r (the Minkowski sum of the
// core and the disk), a grain with flat faces and round corners. A capsule is the two-vertex case
// and a circle the one-vertex case. Its contacts are Hertz contacts of the disk at the nearest
// point of the core (segment_core_contact.hpp): a corner touches as a circle of radius r, a
// face lying on a face as a capsule lying on a capsule, so the scene's contact law acts on it
// unchanged, with the radius of curvature r.
//
// This file holds what the rest of the engine asks of the shape itself: its construction, its
// area and its mass. Its geometry in a world (top, extent, wall depth, outline) is answered by
// shape_geometry.hpp from the core's world vertices, its contacts by segment_core_contact.hpp
// (its family, rounded_polygon_family.hpp, touches as a core of segments).
#pragma once

#include "engine/geometry/convex_polygon.hpp"

namespace gc {

struct RoundedPolygon {
  ConvexPolygon core;   // body frame, counter-clockwise, 3-8 vertices
  double radius_m = 0;  // the sweep (rounding) radius
};

/// The regular rounded polygon of k sides (3 ... 8) with the area of the circle of diameter d and
/// rounding radius r = f d, f in (0, 1/2) (f -> 1/2 is the circle), a core vertex on the body x
/// axis. Its core's circumradius R solves (k/2) sin(2 pi/k) R^2 + 2 k sin(pi/k) r R + pi r^2 = pi d^2/4
/// (core area, the faces swept by r, and the corners, which together make one disk of radius r).
RoundedPolygon regularRoundedPolygon(int sides, double rounding, double diameter_m);

/// The area in the plane: core area + perimeter r + pi r^2.
double roundedPolygonArea_m2(const RoundedPolygon& p);

/// The polar second moment of the area about the body origin, integral of |x|^2 dA: the core, a
/// rectangle of width r on each face and a circular sector of radius r at each corner (its angle
/// the turn of the outward normal there; the sectors make one disk), each exact.
double roundedPolygonPolarMoment_m4(const RoundedPolygon& p);

}  // namespace gc
