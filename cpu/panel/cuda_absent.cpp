// Linked only into builds without the CUDA backend.
#include "common/error.hpp"
#include "cpu/panel/panel_kernels.hpp"

namespace rw::panel {
std::unique_ptr<PanelKernels> make_cuda_panel_kernels() {
  throw Error("panel kernels: this build has no CUDA backend");
}
}  // namespace rw::panel
