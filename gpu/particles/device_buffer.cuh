#pragma once
// RAII owners of CUDA resources (move-only, freed in the destructor, as OpenMM's CudaArray):
// device arrays, pinned host arrays, streams and events. Host code only; usable from g++ and nvcc.
#include <cuda_runtime.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>

#include "gpu/cuda_check.cuh"

namespace rw::particles::gpu {

// A typed device allocation with a name for error messages; capacity grows, never shrinks.
template <class T>
class DeviceArray {
 public:
  DeviceArray() = default;
  explicit DeviceArray(std::string name) : m_name(std::move(name)) {}
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  DeviceArray(DeviceArray&& o) noexcept { swap(o); }
  DeviceArray& operator=(DeviceArray&& o) noexcept {
    swap(o);
    return *this;
  }
  ~DeviceArray() {
    if (m_ptr) cudaFree(m_ptr);
  }
  void swap(DeviceArray& o) noexcept {
    std::swap(m_ptr, o.m_ptr);
    std::swap(m_capacity, o.m_capacity);
    std::swap(m_name, o.m_name);
  }
  // Ensures room for n elements; keeps the first `keep` elements (ordered on `stream`).
  void reserve(std::size_t n, std::size_t keep, cudaStream_t stream) {
    if (n <= m_capacity) return;
    const std::size_t cap = std::max(n, m_capacity + m_capacity / 2);
    T* p = nullptr;
    const cudaError_t err = cudaMalloc(&p, cap * sizeof(T));
    if (err != cudaSuccess)
      throw rw::Error("cudaMalloc of " + std::to_string(cap * sizeof(T)) + " bytes for " + m_name +
                      ": " + cudaGetErrorString(err));
    if (keep > 0)
      RW_CUDA_CHECK(cudaMemcpyAsync(p, m_ptr, keep * sizeof(T), cudaMemcpyDeviceToDevice, stream));
    if (m_ptr) {
      RW_CUDA_CHECK(cudaStreamSynchronize(stream));
      cudaFree(m_ptr);
    }
    m_ptr = p;
    m_capacity = cap;
  }
  T* get() const { return m_ptr; }
  std::size_t capacity() const { return m_capacity; }

 private:
  T* m_ptr = nullptr;
  std::size_t m_capacity = 0;
  std::string m_name;
};

// Page-locked host memory, the only source or target of asynchronous copies.
template <class T>
class PinnedArray {
 public:
  PinnedArray() = default;
  PinnedArray(const PinnedArray&) = delete;
  PinnedArray& operator=(const PinnedArray&) = delete;
  PinnedArray(PinnedArray&& o) noexcept {
    std::swap(m_ptr, o.m_ptr);
    std::swap(m_capacity, o.m_capacity);
  }
  ~PinnedArray() {
    if (m_ptr) cudaFreeHost(m_ptr);
  }
  // Grows without keeping the contents; the caller has synchronised every copy that used it.
  void reserve(std::size_t n) {
    if (n <= m_capacity) return;
    if (m_ptr) cudaFreeHost(m_ptr);
    m_ptr = nullptr;
    m_capacity = 0;
    RW_CUDA_CHECK(cudaMallocHost(&m_ptr, n * sizeof(T)));
    m_capacity = n;
  }
  T* get() const { return m_ptr; }
  std::size_t capacity() const { return m_capacity; }

 private:
  T* m_ptr = nullptr;
  std::size_t m_capacity = 0;
};

class Stream {
 public:
  Stream() { RW_CUDA_CHECK(cudaStreamCreateWithFlags(&m_stream, cudaStreamNonBlocking)); }
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;
  ~Stream() {
    if (m_stream) cudaStreamDestroy(m_stream);
  }
  cudaStream_t get() const { return m_stream; }
  void synchronize() const { RW_CUDA_CHECK(cudaStreamSynchronize(m_stream)); }

 private:
  cudaStream_t m_stream = nullptr;
};

class Event {
 public:
  explicit Event(unsigned flags = cudaEventDisableTiming) {
    RW_CUDA_CHECK(cudaEventCreateWithFlags(&m_event, flags));
  }
  Event(const Event&) = delete;
  Event& operator=(const Event&) = delete;
  ~Event() {
    if (m_event) cudaEventDestroy(m_event);
  }
  cudaEvent_t get() const { return m_event; }
  void record(cudaStream_t s) const { RW_CUDA_CHECK(cudaEventRecord(m_event, s)); }
  void synchronize() const { RW_CUDA_CHECK(cudaEventSynchronize(m_event)); }

 private:
  cudaEvent_t m_event = nullptr;
};

}  // namespace rw::particles::gpu
