// Each backend against the serial FP64 reference on fresh random clouds, plus degenerate inputs.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "common/error.hpp"
#include "cpu/particles/reference_biot_savart.hpp"
#include "tests/particles/engine_fixture.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::test {
namespace {

class EngineParity : public EngineTest {};

double rel_l2(const std::vector<Vec3>& a, const std::vector<Vec3>& ref) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += norm2(a[i] - ref[i]);
    den += norm2(ref[i]);
  }
  return std::sqrt(num / den);
}

// FP32 sums of N = 2000 terms against FP64: each term is rounded at ~6e-8 relative and the sum
// of random-signed terms grows like sqrt(N) while the result does too, so the relative L2 error
// is a few 1e-7 (measured ~2e-7 on the CPU); cancellation in the stretching sums (terms of both
// signs larger than the total) costs up to one digit more. 1e-5 is the FP32 band of STYLE.md
// (1e-5...1e-4); a wrong term or factor shows as O(1e-2) or larger.
TEST_P(EngineParity, RightHandSideMatchesFp64Reference) {
  std::random_device seed;
  for (Kernel k : {Kernel::winckelmans_leonard, Kernel::gaussian}) {
    for (Stretching s : {Stretching::transposed, Stretching::classical}) {
      const unsigned seed_value = seed();
      std::mt19937 rng(seed_value);
      const ParticleArrays cloud = random_cloud(rng, 2000, 0.05, 0.3);
      ParticleOptions o;
      o.kernel = k;
      o.stretching = s;
      auto engine = make(o);
      engine->append(cloud.view());
      const Vec3 free_stream{0.3, -0.2, 0.1};
      std::vector<Vec3f> u, da;
      engine->evaluate_rhs(0.0, free_stream, u, da);
      const auto ps = reference::from_arrays(cloud);
      std::vector<Vec3> ref_u(ps.size()), ref_da(ps.size()), got_u(ps.size()), got_da(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const auto vg = reference::induced(k, ps, ps[i].x);
        ref_u[i] = vg.u;  // compare the induced part: subtract the free stream from the result
        ref_da[i] = reference::stretching(s, ps[i].alpha, vg);
        got_u[i] = Vec3(u[i]) - free_stream;
        got_da[i] = Vec3(da[i]);
      }
      std::printf("[measured] %s kernel %d stretching %d: rel L2 velocity %.2e, dalpha/dt %.2e\n",
                  to_string(GetParam()).c_str(), int(k), int(s), rel_l2(got_u, ref_u),
                  rel_l2(got_da, ref_da));
      EXPECT_LT(rel_l2(got_u, ref_u), 1e-5) << "seed " << seed_value << " kernel " << int(k);
      EXPECT_LT(rel_l2(got_da, ref_da), 1e-5)
          << "seed " << seed_value << " kernel " << int(k) << " stretching " << int(s);
    }
  }
}

// Velocity and gradient at arbitrary points (blade collocation points, probes), same bound.
TEST_P(EngineParity, InducedVelocityAtPointsMatchesFp64Reference) {
  std::random_device seed;
  const unsigned seed_value = seed();
  std::mt19937 rng(seed_value);
  const ParticleArrays cloud = random_cloud(rng, 1500, 0.05, 0.3);
  for (Kernel k : {Kernel::winckelmans_leonard, Kernel::gaussian}) {
    ParticleOptions o;
    o.kernel = k;
    auto engine = make(o);
    engine->append(cloud.view());
    std::vector<Vec3> pts(300);
    for (auto& p : pts) p = random_point(rng, 1.2);
    std::vector<Vec3> u(pts.size());
    std::vector<double> g(9 * pts.size());
    engine->induced_velocity(pts, u, g);
    const auto ps = reference::from_arrays(cloud);
    std::vector<Vec3> ref_u(pts.size());
    double gnum = 0.0, gden = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto vg = reference::induced(k, ps, pts[i]);
      ref_u[i] = vg.u;
      for (int c = 0; c < 9; ++c) {
        gnum += std::pow(g[9 * i + c] - vg.g[c / 3][c % 3], 2);
        gden += std::pow(vg.g[c / 3][c % 3], 2);
      }
    }
    EXPECT_LT(rel_l2(u, ref_u), 1e-5) << "seed " << seed_value;
    EXPECT_LT(std::sqrt(gnum / gden), 1e-5) << "seed " << seed_value;
    // Without gradient the velocity is the same function.
    std::vector<Vec3> u2(pts.size());
    engine->induced_velocity(pts, u2);
    EXPECT_LT(rel_l2(u2, ref_u), 1e-5);
  }
}

TEST_P(EngineParity, EmptyCloudIsHarmless) {
  auto engine = make();
  const ParticleDiagnostics d = engine->step(0.01, 0.0, {1.0, 0.0, 0.0});
  EXPECT_EQ(d.count, 0u);
  EXPECT_EQ(d.non_finite, 0u);
  std::vector<Vec3> pts{{0.1, 0.2, 0.3}}, u(1);
  engine->induced_velocity(pts, u);
  EXPECT_EQ(norm(u[0]), 0.0);
  EXPECT_EQ(engine->prune({}, 0.0), 0u);
  ParticleArrays out;
  engine->download(out);
  EXPECT_EQ(out.size(), 0u);
}

// A lone particle feels only the free stream (its self-induced velocity is r x alpha = 0 at r = 0,
// and its self-stretching alpha x alpha = 0); it must move exactly with the free stream.
TEST_P(EngineParity, OneParticleMovesWithTheFreeStream) {
  auto engine = make();
  ParticleArrays a;
  a.push_back({0.5, -0.25, 2.0}, {0.01, 0.02, -0.03}, 0.1, 3, 0.0);
  engine->append(a.view());
  const Vec3 U{2.0, 0.0, -1.0};
  for (int i = 0; i < 4; ++i) engine->step(0.125, 0.125 * i, U);
  ParticleArrays out;
  engine->download(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out.x[0], 0.5f + 1.0f);
  EXPECT_FLOAT_EQ(out.y[0], -0.25f);
  EXPECT_FLOAT_EQ(out.z[0], 2.0f - 0.5f);
  EXPECT_FLOAT_EQ(out.alpha_z[0], -0.03f);
  EXPECT_EQ(out.tag[0], 3);
}

// Without mutual induction (the prescribed early wake) two strong particles 5 cm apart, which
// would turn about each other at ~0.3 m/s, move with the free stream alone and keep their
// strengths; induced_velocity at a point still sums both. Switched back on, the pair moves again.
TEST_P(EngineParity, MutualInductionOffMovesWithTheFreeStreamOnly) {
  auto engine = make();
  ParticleArrays a;
  a.push_back({0.0, 0.0, 0.0}, {0.0, 0.0, 0.01}, 0.02, 0, 0.0);
  a.push_back({0.05, 0.0, 0.0}, {0.01, 0.0, 0.0}, 0.02, 1, 0.0);
  engine->append(a.view());
  const Vec3 U{1.0, 0.5, 0.0};
  engine->set_mutual_induction(false);
  for (int i = 0; i < 4; ++i) engine->step(0.01, 0.01 * i, U);
  ParticleArrays out;
  engine->download(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out.x[0], 0.04f, 1e-6f);
  EXPECT_NEAR(out.y[0], 0.02f, 1e-6f);
  EXPECT_NEAR(out.x[1], 0.09f, 1e-6f);
  EXPECT_FLOAT_EQ(out.alpha_x[1], 0.01f);
  EXPECT_FLOAT_EQ(out.alpha_y[1], 0.0f);
  std::vector<Vec3> p{{0.025, 0.0, 0.1}}, u(1);
  engine->induced_velocity(p, u);
  EXPECT_GT(norm(u[0]), 1e-3);
  engine->set_mutual_induction(true);
  engine->step(0.01, 0.04, U);
  engine->download(out);
  // Particle 0 moves particle 1 sideways at ~0.3 m/s (r x alpha_0 along y): ~3 mm in the step.
  EXPECT_GT(std::abs(out.y[1] - out.y[0]), 1e-3);
}

// Coincident particles (the near-wake strip can trail two at one point): the regularised kernel is
// finite at r = 0, so no NaN anywhere, and two identical coincident particles induce nothing on
// each other (r = 0).
TEST_P(EngineParity, CoincidentParticlesStayFinite) {
  for (Kernel k : {Kernel::winckelmans_leonard, Kernel::gaussian}) {
    ParticleOptions o;
    o.kernel = k;
    auto engine = make(o);
    ParticleArrays a;
    for (int i = 0; i < 3; ++i) a.push_back({0.1, 0.1, 0.1}, {0.0, 0.0, 0.01 * (i + 1)}, 0.05);
    a.push_back({0.1, 0.1, 0.1}, {0.01, 0.0, 0.0}, 0.05);
    engine->append(a.view());
    std::vector<Vec3f> u, da;
    engine->evaluate_rhs(0.0, {}, u, da);
    for (std::size_t i = 0; i < u.size(); ++i) {
      EXPECT_EQ(norm(Vec3(u[i])), 0.0);
      EXPECT_TRUE(std::isfinite(da[i].x + da[i].y + da[i].z));
    }
    const ParticleDiagnostics d = engine->step(0.01, 0.0, {});
    EXPECT_EQ(d.non_finite, 0u);
    std::vector<Vec3> pts{{0.1, 0.1, 0.1}}, v(1);
    std::vector<double> g(9);
    engine->induced_velocity(pts, v, g);
    for (double x : g) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST_P(EngineParity, BadBatchIsAnInputError) {
  auto engine = make();
  ParticleArrays a;
  a.push_back({0, 0, 0}, {0, 0, 1}, 0.0);
  EXPECT_THROW(engine->append(a.view()), InputError);
  ParticleArrays b;
  b.push_back({std::nan(""), 0, 0}, {0, 0, 1}, 0.1);
  EXPECT_THROW(engine->append(b.view()), InputError);
  ParticleOptions o;
  o.kinematic_viscosity_m2_s = -1.0;
  EXPECT_THROW(make(o), InputError);
  o = {};
  o.cuda_block_size = 100;
  EXPECT_THROW(make(o), InputError);
}

// Prune keeps survivors in order, with their tags and birth times.
TEST_P(EngineParity, PruneByBoxAgeAndStrength) {
  auto engine = make();
  ParticleArrays a;
  for (int i = 0; i < 1000; ++i) {
    const double x = -2.0 + 4.0 * i / 1000.0;  // half of them outside |x| <= 1
    a.push_back({x, 0.0, 0.0}, {0.0, 0.0, i % 10 == 0 ? 1e-9 : 1e-3}, 0.1, i, 0.001 * i);
  }
  engine->append(a.view());
  PruneCriteria c;
  c.use_box = true;
  c.keep_box = {{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
  c.max_age_s = 0.8;  // at time 1.5 s: born before 0.7 s goes
  c.min_alpha_m3_s = 1e-6;
  const std::size_t removed = engine->prune(c, 1.5);
  ParticleArrays out;
  engine->download(out);
  std::vector<int> expected;
  for (int i = 0; i < 1000; ++i) {
    const double x = float(-2.0 + 4.0 * i / 1000.0);
    const bool keep = std::abs(x) <= 1.0 && 1.5 - double(float(0.001 * i)) <= 0.8 && i % 10 != 0;
    if (keep) expected.push_back(i);
  }
  ASSERT_EQ(out.size(), expected.size());
  EXPECT_EQ(removed, 1000u - expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) {
    EXPECT_EQ(out.tag[j], expected[j]);
    EXPECT_FLOAT_EQ(out.birth_time[j], float(0.001 * expected[j]));
  }
}

// A step that blows up stops with a DivergenceError instead of returning garbage: two strong
// particles close together with a huge time step make the stretching grow beyond the bound.
TEST_P(EngineParity, BlowUpIsADivergenceError) {
  ParticleOptions o;
  o.stretching = Stretching::classical;
  auto engine = make(o);
  ParticleArrays a;
  a.push_back({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.05);
  a.push_back({0.03, 0.02, 0.0}, {0.0, 1.0, 0.5}, 0.05);
  engine->append(a.view());
  EXPECT_THROW(
      {
        for (int i = 0; i < 50; ++i) engine->step(10.0, 10.0 * i, {});
      },
      DivergenceError);
}

// Appending from the engine's own memory space (a batch handed out by another engine's
// particles()) gives the same state as appending from the host.
TEST_P(EngineParity, AppendRawMatchesHostAppend) {
  std::mt19937 rng(8);
  const ParticleArrays a = random_cloud(rng, 100, 0.1, 0.2);
  auto producer = make();
  producer->append(a.view());
  auto e = make();
  e->append(a.view());
  e->append_raw(producer->particles(), nullptr);
  ParticleArrays out;
  e->download(out);
  ASSERT_EQ(out.size(), 200u);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_EQ(out.x[100 + i], a.x[i]);
    EXPECT_EQ(out.alpha_y[100 + i], a.alpha_y[i]);
    EXPECT_EQ(out.tag[100 + i], a.tag[i]);
  }
  e->step(0.01, 0.0, {});
}

// move() sets exactly the positions it is given and leaves every other field and particle as it
// was; bad arguments are InputErrors.
TEST_P(EngineParity, MoveSetsOnlyTheGivenPositions) {
  std::mt19937 rng(9);
  const ParticleArrays a = random_cloud(rng, 50, 0.1, 0.2);
  auto e = make();
  e->append(a.view());
  const std::vector<std::uint32_t> index = {3, 17, 49};
  const std::vector<Vec3f> to = {{1.0f, 2.0f, 3.0f}, {-1.0f, 0.5f, 0.25f}, {0.0f, 0.0f, 7.0f}};
  e->move(index, to);
  ParticleArrays out;
  e->download(out);
  ASSERT_EQ(out.size(), a.size());
  for (std::size_t i = 0, m = 0; i < a.size(); ++i) {
    const bool moved = m < index.size() && index[m] == i;
    const Vec3f x = moved ? to[m++] : Vec3f{a.x[i], a.y[i], a.z[i]};
    EXPECT_EQ(out.x[i], x.x) << i;
    EXPECT_EQ(out.y[i], x.y) << i;
    EXPECT_EQ(out.z[i], x.z) << i;
    EXPECT_EQ(out.alpha_x[i], a.alpha_x[i]) << i;
    EXPECT_EQ(out.sigma[i], a.sigma[i]) << i;
    EXPECT_EQ(out.tag[i], a.tag[i]) << i;
  }
  const std::vector<std::uint32_t> beyond = {50};
  EXPECT_THROW(e->move(beyond, std::vector<Vec3f>{{0.0f, 0.0f, 0.0f}}), InputError);
  EXPECT_THROW(e->move(index, std::span<const Vec3f>(to).subspan(0, 2)), InputError);
  const std::vector<Vec3f> nan = {{0.0f, std::nanf(""), 0.0f}};
  EXPECT_THROW(e->move(std::vector<std::uint32_t>{0}, nan), InputError);
}

// A particle carried past the distance bound stops the run, and the message says where and when.
TEST_P(EngineParity, DistanceBoundIsADivergenceError) {
  ParticleOptions o;
  o.max_distance_m = 10.0;
  auto engine = make(o);
  ParticleArrays a;
  a.push_back({0.0, 0.0, 0.0}, {0.0, 0.0, 1e-3}, 0.1);
  engine->append(a.view());
  engine->step(1.0, 0.0, {5.0, 0.0, 0.0});  // 5 m from the origin: fine
  try {
    engine->step(1.0, 1.0, {10.0, 0.0, 0.0});  // 15 m
    FAIL() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 1 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("from the origin"), std::string::npos) << e.what();
  }
}

// Asynchronous download returns the state after the queued work: with the Euler integrator the
// positions after one step are x0 + dt u(x0), u from evaluate_rhs before the step, to float
// rounding (1e-6 m on positions of order 1 m); a download of the state before the step would miss
// by dt |u| >= 0.01 m, the free stream alone.
TEST_P(EngineParity, DownloadAfterStepsMatchesState) {
  std::mt19937 rng(5);
  ParticleOptions o;
  o.integrator = Integrator::euler;
  auto engine = make(o);
  const ParticleArrays cloud = random_cloud(rng, 333, 0.1, 0.2);
  engine->append(cloud.view());
  const Vec3 stream{0.0, 0.0, 1.0};
  std::vector<Vec3f> u, dalpha;
  engine->evaluate_rhs(0.0, stream, u, dalpha);
  const double dt = 0.01;
  engine->step(dt, 0.0, stream);
  engine->begin_download();
  const ParticleArraysView v = engine->finish_download();
  ASSERT_EQ(v.count, 333u);
  const ParticleArraysView v0 = cloud.view();
  for (std::size_t i = 0; i < v.count; ++i) {
    EXPECT_NEAR(v.x[i], v0.x[i] + dt * u[i].x, 1e-6) << i;
    EXPECT_NEAR(v.y[i], v0.y[i] + dt * u[i].y, 1e-6) << i;
    EXPECT_NEAR(v.z[i], v0.z[i] + dt * u[i].z, 1e-6) << i;
  }
}

RW_INSTANTIATE_FOR_BACKENDS(EngineParity);

}  // namespace
}  // namespace rw::particles::test
