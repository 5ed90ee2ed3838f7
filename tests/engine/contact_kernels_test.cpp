// One test per contact-kernel instantiation a scene can select: 2 normal laws x {no tangential,
// tangential history} x {no rolling, elastic-plastic rolling} x rotation on or off where the slots
// allow both (off only without tangential and rolling slots, on there when the shapes make
// torques). Each runs an oblique collision of two grains and checks what holds for every law:
// the kernel bound is the one the scene asks for, the history has the size the slots declare,
// linear and angular momentum are conserved to round-off (pair forces are equal, opposite and act
// at one point; rolling torques are couples), and the collision dissipates about what e says.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "engine/contact/contact_law.hpp"
#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

struct Kernel {
  NormalLaw normal;
  bool tangential, rolling, glued;  // glued: N2 grains (off-centre circles: rotation without T or R)
  const char* expected;
};

void PrintTo(const Kernel& k, std::ostream* os) { *os << k.expected; }

double angularMomentum(const World& w) {
  const GrainStore& g = w.grains();
  double l = 0;
  for (std::size_t i = 0; i < g.bodyCount(); ++i)
    l += g.mass_kg[i] * (g.x_m[i] * g.vy_m_s[i] - g.y_m[i] * g.vx_m_s[i]) + g.omega_rad_s[i] / g.inv_inertia_1_kg_m2[i];
  return l;
}

class ContactKernel : public ::testing::TestWithParam<Kernel> {};

TEST_P(ContactKernel, AnObliqueCollisionConservesMomentumAndDissipates) {
  const Kernel& k = GetParam();
  Material m = test::thesisMaterial(0.5, k.tangential ? 0.5 : 0.0);
  m.rolling_friction = k.rolling ? 0.1 : 0.0;
  const test::Effective eff = test::sphereSphere(m, d);
  const double v = 0.5;
  WorldSettings s = test::settings(m, 0.0, eff.contactTime_s(v) / 20,
                                   k.tangential ? TangentialLaw::History : TangentialLaw::None);
  s.contact.normal = k.normal;
  s.contact.rolling = k.rolling ? RollingLaw::ElasticPlastic : RollingLaw::None;
  World w(s);
  const GrainShape shape = k.glued ? gluedGrain(2, d) : circleGrain(d);
  const double reach = k.glued ? 1.5 * d : 0.5 * d;  // centre to the far end of the grain
  // Offset by 0.3 d across the line of approach; spinning so that the rolling slot has work too.
  w.addGrain(shape, -reach - 0.6 * d, -0.15 * d, 0, 0.5 * v, 0, 40);
  w.addGrain(shape, reach + 0.6 * d, 0.15 * d, 0, -0.5 * v, 0, -10);
  w.prepare();
  EXPECT_EQ(w.kernelName(), k.expected);
  EXPECT_EQ(w.pairs().historySize(), (k.tangential ? 1 : 0) + (k.rolling ? 1 : 0));
  const GrainStore& g = w.grains();
  const double px0 = g.mass_kg[0] * g.vx_m_s[0] + g.mass_kg[1] * g.vx_m_s[1];
  const double l0 = angularMomentum(w);
  const double p_scale = g.mass_kg[0] * v, l_scale = p_scale * d;
  const double e0 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  ASSERT_TRUE(test::stepThroughOneCollision(w, 200000)) << "they must collide";
  ASSERT_TRUE(w.contacts().empty()) << "and part";
  const double px1 = g.mass_kg[0] * g.vx_m_s[0] + g.mass_kg[1] * g.vx_m_s[1];
  const double py1 = g.mass_kg[0] * g.vy_m_s[0] + g.mass_kg[1] * g.vy_m_s[1];
  EXPECT_NEAR((px1 - px0) / p_scale, 0.0, 1e-12);
  EXPECT_NEAR(py1 / p_scale, 0.0, 1e-12);
  EXPECT_NEAR((angularMomentum(w) - l0) / l_scale, 0.0, 1e-12);
  const double e1 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  // Circles meet with their centres 0.3 d apart across the line of approach, so the normal at
  // impact makes sin = 0.3 with it: the normal relative speed is v cos, and e = 0.5 takes
  // 1 - e^2 = 3/4 of the normal part of the relative kinetic energy, (1/2)(m/2)(v cos)^2. Without
  // friction that is all that is lost, within 3%: the normal turns a little while the circles
  // slide past each other, and the contact is integrated at dt = t_c / 20 (measured: Hertz 1.0%,
  // Hooke 2.4% above). Friction takes measurably more; rolling resistance alone at least as much
  // (it brakes the spins). Glued grains turn as they meet: they only dissipate.
  EXPECT_LT(e1, e0) << "dissipates";
  if (!k.glued) {
    const double cos2 = 1 - 0.3 * 0.3;
    const double normal_loss_J = 0.75 * 0.5 * (0.5 * g.mass_kg[0]) * v * v * cos2;
    const double ratio = (e0 - e1) / normal_loss_J;
    if (k.tangential) {
      EXPECT_GT(ratio, 1.03) << "friction takes more than the normal loss";
    } else if (k.rolling) {
      EXPECT_GT(ratio, 0.97) << "at least the normal loss";
    } else {
      EXPECT_NEAR(ratio, 1.0, 0.03) << "the normal part alone, (1 - e^2) of it";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryInstantiation, ContactKernel,
    ::testing::Values(
        Kernel{NormalLaw::Hertz, false, false, false, "hertz + tangential none + rolling none, no rotation"},
        Kernel{NormalLaw::Hertz, false, false, true, "hertz + tangential none + rolling none, rotation"},
        Kernel{NormalLaw::Hertz, false, true, false, "hertz + tangential none + rolling elastic_plastic, rotation"},
        Kernel{NormalLaw::Hertz, true, false, false, "hertz + tangential history + rolling none, rotation"},
        Kernel{NormalLaw::Hertz, true, true, false, "hertz + tangential history + rolling elastic_plastic, rotation"},
        Kernel{NormalLaw::Hooke, false, false, false, "hooke + tangential none + rolling none, no rotation"},
        Kernel{NormalLaw::Hooke, false, false, true, "hooke + tangential none + rolling none, rotation"},
        Kernel{NormalLaw::Hooke, false, true, false, "hooke + tangential none + rolling elastic_plastic, rotation"},
        Kernel{NormalLaw::Hooke, true, false, false, "hooke + tangential history + rolling none, rotation"},
        Kernel{NormalLaw::Hooke, true, true, false, "hooke + tangential history + rolling elastic_plastic, rotation"}),
    [](const ::testing::TestParamInfo<Kernel>& i) {
      const Kernel& k = i.param;
      return std::string(k.normal == NormalLaw::Hooke ? "hooke" : "hertz") + (k.tangential ? "_tangential" : "") +
             (k.rolling ? "_rolling" : "") + (k.glued ? "_glued" : "");
    });

}  // namespace
}  // namespace gc
