#pragma once
// Every engine test is written once and instantiated for each backend (OpenMM's tests/TestX.h
// pattern); the CUDA instances skip cleanly where no device is present.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "common/backend.hpp"
#include "common/particle_engine.hpp"

namespace rw::particles::test {

class EngineTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    if (GetParam() == Backend::cuda && cuda_device_info().device_count == 0)
      GTEST_SKIP() << "no CUDA device: " << cuda_device_info().error;
  }
  std::unique_ptr<ParticleEngine> make(const ParticleOptions& o = {}) const {
    return make_particle_engine(GetParam(), o);
  }
};

inline std::string backend_name(const ::testing::TestParamInfo<Backend>& info) {
  return to_string(info.param);
}

}  // namespace rw::particles::test

#define RW_INSTANTIATE_FOR_BACKENDS(Suite)                                             \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite,                                            \
                           ::testing::Values(::rw::Backend::cpu, ::rw::Backend::cuda), \
                           ::rw::particles::test::backend_name)
