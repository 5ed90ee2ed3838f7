// Where two capsules (or a capsule and a circle: a capsule of zero length) touch.
//
// The contact is at the closest points of the two core segments: overlap = r_a + r_b - distance,
// normal along the line joining them. When the segments are nearly parallel that closest pair jumps
// from one end of the overlapping stretch to the other as the grains rock, which makes a capsule
// lying on another creep. So from 10 degrees down to parallel the contact blends into two points
// at the ends of the overlapping stretch (the part of a whose projection falls on b), which share
// the load: blend weights (1 - w) for the closest point and w/2 for each end, with
// w = (cos^2 theta - cos^2 10deg) / (1 - cos^2 10deg), clamped to [0, 1].
//
// Only touching points carry load, and their weights are renormalised over them in proportion to
// w_i * overlap_i:  W_i = w_i d_i / sum_j w_j d_j.  A point that is about to stop touching
// (d_i -> 0) thus hands its share to the others continuously, the weights of a touching contact
// always sum to 1 (the contact never softens: one touching point carries the whole Hertz force),
// and two points equally deep share the load as w. The normal force is sum W_i Fn(d_i) at each
// point's place, the elastic energy sum W_i E(d_i), the tangential stiffness and damping
// sum W_i kt(d_i) and sum W_i gamma_t(d_i): force, energy and stiffness of one contact are the same
// weighted sums (contact_assembler.hpp).
#pragma once

#include "engine/contact/contact_points.hpp"

namespace gc {

/// Capsule a: core centre ca, half vector ha (the core is ca +- ha), radius ra; the same for b.
ContactPoints capsuleContact(Vec2 ca, Vec2 ha, double ra, Vec2 cb, Vec2 hb, double rb);

}  // namespace gc
