#include <iostream>
#include "common/backend.hpp"
int main() {
  const auto& d = rw::cuda_device_info();
  std::cout << "rotorwake " << RW_VERSION << " cuda compiled " << d.compiled << " devices " << d.device_count << "\n";
}
