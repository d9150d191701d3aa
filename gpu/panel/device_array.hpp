#pragma once
// Move-only owner of one device allocation (OpenMM's CudaArray habit): named, grown on demand,
// freed in the destructor. Host code only (compiled by the host compiler against the runtime).
#include <cuda_runtime.h>

#include <cstddef>
#include <string>
#include <utility>

#include "gpu/cuda_check.cuh"

namespace rw::panel::cuda {

template <class T>
class DeviceArray {
 public:
  explicit DeviceArray(std::string name) : m_name(std::move(name)) {}
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  DeviceArray(DeviceArray&& o) noexcept
      : m_name(std::move(o.m_name)),
        m_ptr(std::exchange(o.m_ptr, nullptr)),
        m_capacity(std::exchange(o.m_capacity, 0)) {}
  ~DeviceArray() {
    if (m_ptr) cudaFree(m_ptr);
  }
  // Makes room for n elements (contents are not kept when it grows).
  void reserve(std::size_t n) {
    if (n <= m_capacity) return;
    if (m_ptr) RW_CUDA_CHECK(cudaFree(m_ptr));
    m_ptr = nullptr;
    RW_CUDA_CHECK(cudaMalloc(reinterpret_cast<void**>(&m_ptr), n * sizeof(T)));
    m_capacity = n;
  }
  void upload(const T* host, std::size_t n, cudaStream_t stream) {
    reserve(n);
    if (n)
      RW_CUDA_CHECK(cudaMemcpyAsync(m_ptr, host, n * sizeof(T), cudaMemcpyHostToDevice, stream));
  }
  void download(T* host, std::size_t n, cudaStream_t stream) const {
    if (n)
      RW_CUDA_CHECK(cudaMemcpyAsync(host, m_ptr, n * sizeof(T), cudaMemcpyDeviceToHost, stream));
  }
  T* get() const { return m_ptr; }
  const std::string& name() const { return m_name; }

 private:
  std::string m_name;
  T* m_ptr = nullptr;
  std::size_t m_capacity = 0;
};

}  // namespace rw::panel::cuda
