#pragma once
// The vortex-particle engine: one abstract interface, one implementation per backend (OpenMP on the
// CPU, CUDA on the GPU), chosen by make_particle_engine(rw::Backend, ...). The solver sees only
// this header. Host-only: no CUDA types; streams travel as void* (a cudaStream_t on the CUDA
// backend, ignored on the CPU backend).
//
// Equations (Winckelmans & Leonard, J. Comput. Phys. 109, 1993), for every particle p:
//   dx_p/dt     = U_free + u_particles(x_p) + u_external(x_p, t)
//   dalpha_p/dt = stretching of alpha_p by grad(u_particles + u_external) at x_p
//   dsigma_p/dt = nu / sigma_p                      (core spreading only)
// with u_particles the regularised Biot-Savart sum in common/vortex_kernels.hpp.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/backend.hpp"
#include "common/particle_types.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

// Velocity induced by something other than the particles and the free stream (blade panels, the
// near-wake strip), implemented per backend by the module that owns those elements. It is called at
// every Runge-Kutta stage with the particles' stage positions.
class ExternalField {
 public:
  virtual ~ExternalField() = default;
  // Adds the velocity (m/s) induced at p's positions to out.u/v/w and, when want_gradient, its
  // gradient du_i/dx_j (1/s) to out.grad (which then holds 9 valid pointers). All pointers are in
  // the engine's memory space (device pointers for the CUDA engine, on `stream`, a cudaStream_t;
  // host pointers for the CPU engine, stream null). time_s is the stage time.
  virtual void add_velocity(const ParticleArraysView& p, const MutableVelocityView& out,
                            bool want_gradient, double time_s, void* stream) = 0;
};

class ParticleEngine {
 public:
  virtual ~ParticleEngine() = default;
  ParticleEngine() = default;
  ParticleEngine(const ParticleEngine&) = delete;
  ParticleEngine& operator=(const ParticleEngine&) = delete;

  virtual Backend backend() const = 0;
  virtual const ParticleOptions& options() const = 0;
  virtual std::size_t count() const = 0;

  // Appends a batch given in host memory (copied before return on the CPU backend; staged through
  // pinned memory and uploaded asynchronously on the CUDA backend: the caller may reuse its arrays
  // as soon as append returns). InputError for non-finite values or sigma <= 0.
  virtual void append(const ParticleArraysView& host_batch) = 0;
  // Appends a batch already in the engine's memory space (device pointers on the CUDA backend,
  // e.g. particles made from the near-wake strip on the GPU; the copy is ordered after the work
  // queued on `stream` and the engine's later work waits for it). Not validated element by
  // element: the producer keeps it finite; the next step's guards catch NaN all the same.
  virtual void append_raw(const ParticleArraysView& batch, void* stream) = 0;
  virtual void clear() = 0;

  // Non-owning; null removes it. The field must outlive its use by the engine.
  virtual void set_external_field(ExternalField* field) = 0;
  // Off: step() and evaluate_rhs() leave out the particles' velocity on each other (and their
  // mutual stretching), so the particles move with the free stream and the external field alone:
  // a prescribed-transport wake. induced_velocity() at points still sums every particle. On by
  // default.
  virtual void set_mutual_induction(bool on) = 0;
  // Pedrizzetti relaxation inside every following step (common/particle_relaxation.hpp), factor
  // f in [0, 1]; 0 (the default) relaxes nothing. The step's last Runge-Kutta stage then evaluates
  // the particles' full velocity gradient instead of its contraction with the strengths, takes the
  // stretching from it, and after the stage's update turns every strength towards the vorticity
  // of the particle field at that stage (external field excluded), as FLOWVPM relaxes in its last
  // stage (Alvarez & Ning 2022): no gradient pass of its own, the vorticity O(dt) older than the
  // step's end. Nothing is relaxed while mutual induction is off.
  virtual void set_relaxation(double factor) = 0;

  // One time step of length dt_s starting at time_s: convect, stretch (and diffuse) every particle
  // with the configured integrator. Returns the diagnostics of the new state; throws
  // DivergenceError when a blow-up guard of ParticleOptions trips (the state is then undefined).
  virtual ParticleDiagnostics step(double dt_s, double time_s, const Vec3& free_stream_m_s) = 0;

  // Right-hand side at the current state (velocity including free stream and external field, and
  // d(alpha)/dt), returned to the host; for tests and benchmarks.
  virtual void evaluate_rhs(double time_s, const Vec3& free_stream_m_s,
                            std::vector<Vec3f>& velocity_m_s,
                            std::vector<Vec3f>& dalpha_dt_m3_s2) = 0;

  // Velocity induced by the particles alone (no free stream, no external field) at host points;
  // overwrites velocity_m_s (size = points). When gradient_1_s is non-empty it must hold
  // 9 * points.size() values and receives du_i/dx_j at [9 * k + 3 * i + j].
  virtual void induced_velocity(std::span<const Vec3> points_m, std::span<Vec3> velocity_m_s,
                                std::span<double> gradient_1_s = {}) = 0;

  // Same, with points and output in the engine's memory space (device pointers on `stream` for the
  // CUDA engine, host pointers for the CPU engine). ADDS to out. Asynchronous on the CUDA backend.
  virtual void induced_velocity_raw(const PointsView& points, const MutableVelocityView& out,
                                    void* stream) = 0;

  // The current particle arrays in the engine's memory space, valid until the next call that
  // changes the particle set (append, prune, clear, step). For ExternalField implementations
  // and device-side post-processing.
  virtual ParticleArraysView particles() const = 0;

  // Moves the particles index[k] to position[k] (host arrays of equal length; a few particles:
  // the push-out of blade crossings), leaving everything else as it is. InputError for an index
  // out of range or a non-finite position.
  virtual void move(std::span<const std::uint32_t> index, std::span<const Vec3f> position) = 0;

  // Removes particles matching any criterion (stream compaction; order preserved). Returns the
  // number removed.
  virtual std::size_t prune(const PruneCriteria& criteria, double time_s) = 0;

  // Diagnostics of the current state; with_energy adds one O(N^2) velocity pass.
  virtual ParticleDiagnostics diagnostics(bool with_energy = false) = 0;

  // Output: begin_download() starts copying the current state to host memory (pinned, on the
  // engine's own copy stream, ordered after the work queued so far) and returns at once;
  // finish_download() waits and returns a host view valid until the next begin_download().
  virtual void begin_download() = 0;
  virtual ParticleArraysView finish_download() = 0;
  // Synchronous convenience copy into owning host arrays.
  virtual void download(ParticleArrays& out);
};

// The engine for a backend. Backend::cuda throws rw::Error when this build has no CUDA backend or
// no device is usable.
std::unique_ptr<ParticleEngine> make_particle_engine(Backend backend,
                                                     const ParticleOptions& options = {});

// Backend factories behind make_particle_engine. The CUDA one comes from gpu/particles, or from a
// CPU file that throws rw::Error when the CUDA backend is not built.
std::unique_ptr<ParticleEngine> make_cpu_particle_engine(const ParticleOptions& options);
std::unique_ptr<ParticleEngine> make_cuda_particle_engine(const ParticleOptions& options);

// InputError naming `context` when an option is out of range (viscosity < 0, block size, ...).
void validate(const ParticleOptions& options, const char* context = "particle options");

}  // namespace rw::particles
