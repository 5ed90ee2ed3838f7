#include "engine/grain_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/families/registry.hpp"
#include "engine/index_list.hpp"
#include "engine/units.hpp"

namespace gc {

int GrainStore::addGrain(const GrainShape& shape, const MassProperties& mass, double x, double y,
                         double angle) {
  const int id = static_cast<int>(bodyCount());
  x_m.push_back(x);
  y_m.push_back(y);
  angle_rad.push_back(angle);
  vx_m_s.push_back(0);
  vy_m_s.push_back(0);
  omega_rad_s.push_back(0);
  fx_N.push_back(0);
  fy_N.push_back(0);
  torque_N_m.push_back(0);
  mass_kg.push_back(mass.mass_kg);
  inv_mass_1_kg.push_back(1.0 / mass.mass_kg);
  inv_inertia_1_kg_m2.push_back(1.0 / mass.inertia_kg_m2);
  first_shape.push_back(static_cast<int>(shapeCount()));
  shape_count.push_back(static_cast<int>(shape.parts.size()));
  const double c = std::cos(angle), s = std::sin(angle);
  double reach = 0;
  auto addPart = [&](double lx, double ly, double radius, double half_length, double axis, ShapeFamily family) {
    shape_body.push_back(id);
    shape_lx_m.push_back(lx);
    shape_ly_m.push_back(ly);
    shape_radius_m.push_back(radius);
    shape_half_length_m.push_back(half_length);
    shape_axis_rad.push_back(axis);
    shape_axis_cos_.push_back(std::cos(axis));
    shape_axis_sin_.push_back(std::sin(axis));
    shape_x_m.push_back(x + c * lx - s * ly);
    shape_y_m.push_back(y + s * lx + c * ly);
    shape_hx_m.push_back(half_length * std::cos(angle + axis));
    shape_hy_m.push_back(half_length * std::sin(angle + axis));
    shape_poly_first.push_back(-1);
    shape_poly_count.push_back(0);
    shape_rounding_m.push_back(0);
    shape_family.push_back(family);
    shape_longest_edge_m.push_back(0);
    reach = std::max(reach, std::hypot(lx, ly) + half_length + radius);
    if (lx != 0 || ly != 0) has_offset_shapes = true;
  };
  // A polygon's or a rounded polygon's core: centred on its centroid (its bounding circle's centre,
  // of its circumradius plus the rounding), the vertices kept in the body frame.
  auto addVertices = [&](const ConvexPolygon& poly, double rounding_m, ShapeFamily family) {
    const Vec2 centre = polygonCentroid(poly);
    double radius = 0;
    for (int i = 0; i < poly.count; ++i) radius = std::max(radius, std::hypot(poly.v[i].x - centre.x, poly.v[i].y - centre.y));
    addPart(centre.x, centre.y, radius + rounding_m, 0.0, 0.0, family);
    shape_rounding_m.back() = rounding_m;
    shape_poly_first.back() = static_cast<int>(poly_lx_m.size());
    shape_poly_count.back() = poly.count;
    shape_longest_edge_m.back() = polygonLongestEdge_m(poly);
    for (int i = 0; i < poly.count; ++i) {
      poly_lx_m.push_back(poly.v[i].x);
      poly_ly_m.push_back(poly.v[i].y);
      poly_x_m.push_back(x + c * poly.v[i].x - s * poly.v[i].y);
      poly_y_m.push_back(y + s * poly.v[i].x + c * poly.v[i].y);
    }
  };
  for (const ShapePart& part : shape.parts) {
    if (part.core.count > 0) addVertices(part.core, part.radius_m, part.family);
    else addPart(part.x_m, part.y_m, part.radius_m, part.half_length_m, part.axis_rad, part.family);
    // What the family declares: the part's area, its wall slots and the contact path it needs.
    visitFamily(part.family, [&](auto family) {
      using F = decltype(family);
      shape_area_m2.push_back(F::partArea_m2(part));
      wall_ends = std::max<std::size_t>(wall_ends, static_cast<std::size_t>(F::wallEnds(part)));
      has_capsules = has_capsules || F::kContact == ContactKind::Capsule;
      has_polygons = has_polygons || F::kContact == ContactKind::Area;
      has_segment_cores = has_segment_cores || F::kContact == ContactKind::Segments;
    });
  }
  // The area law of sharp polygons and the Hertz contacts of rounded ones have no contact between
  // them (a scene holds one kind of grain).
  if (has_polygons && has_segment_cores)
    throw std::invalid_argument("sharp and rounded polygons cannot share a world: their contact laws do not meet");
  reach_m.push_back(reach);
  return id;
}

void GrainStore::updateShapePositions(const std::vector<int>* bodies) {
  if (!has_offset_shapes && !has_capsules && !has_polygons && !has_segment_cores) {
    // One centred circle per body: shape i belongs to body i.
    if (!bodies) {
      shape_x_m = x_m;
      shape_y_m = y_m;
      return;
    }
    for (const int b : *bodies) {
      shape_x_m[b] = x_m[b];
      shape_y_m[b] = y_m[b];
    }
    return;
  }
  // One cosine and sine per body; a capsule's half vector is its body-frame half vector turned
  // by the body's rotation (no trigonometry per shape).
  const IndexList walk = IndexList::of(bodies, bodyCount());
  for (std::size_t j = 0; j < walk.size(); ++j) {
    const std::size_t b = walk[j];
    const double c = std::cos(angle_rad[b]), s = std::sin(angle_rad[b]);
    for (int i = first_shape[b]; i < first_shape[b] + shape_count[b]; ++i) {
      shape_x_m[i] = x_m[b] + c * shape_lx_m[i] - s * shape_ly_m[i];
      shape_y_m[i] = y_m[b] + s * shape_lx_m[i] + c * shape_ly_m[i];
      if (shape_half_length_m[i] > 0) {
        const double hx = shape_half_length_m[i] * shape_axis_cos_[i], hy = shape_half_length_m[i] * shape_axis_sin_[i];
        shape_hx_m[i] = c * hx - s * hy;
        shape_hy_m[i] = s * hx + c * hy;
      }
    }
  }
  if (!has_polygons && !has_segment_cores) return;
  // Polygon vertices, in a pass of their own so that grains without polygons pay nothing for them.
  for (std::size_t j = 0; j < walk.size(); ++j) {
    const std::size_t b = walk[j];
    const double c = std::cos(angle_rad[b]), s = std::sin(angle_rad[b]);
    for (int i = first_shape[b]; i < first_shape[b] + shape_count[b]; ++i) {
      if (shape_poly_first[i] < 0) continue;
      for (int v = shape_poly_first[i]; v < shape_poly_first[i] + shape_poly_count[i]; ++v) {
        poly_x_m[v] = x_m[b] + c * poly_lx_m[v] - s * poly_ly_m[v];
        poly_y_m[v] = y_m[b] + s * poly_lx_m[v] + c * poly_ly_m[v];
      }
    }
  }
}

}  // namespace gc
