#include "checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/run_directory.hpp"

namespace rw::coupling {

namespace {

constexpr char kMagic[8] = {'R', 'W', 'C', 'K', 'P', 'T', '\0', '\1'};
constexpr std::uint32_t kVersion = 1;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

template <class T>
void put_raw(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct Cursor {
  const std::string& data;
  std::size_t pos;
  const std::string& file;
  template <class T>
  T raw() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  void take(void* dst, std::size_t n) {
    if (pos + n > data.size()) throw InputError(file + ": checkpoint is truncated");
    std::memcpy(dst, data.data() + pos, n);
    pos += n;
  }
};

template <class T>
Checkpoint::Array read_array(Cursor& c, std::uint64_t count) {
  if (count > c.data.size() / sizeof(T)) throw InputError(c.file + ": checkpoint is truncated");
  std::vector<T> v(count);
  c.take(v.data(), count * sizeof(T));
  return v;
}

}  // namespace

template <class T>
const std::vector<T>& Checkpoint::get(const std::string& name, const char* type) const {
  const auto it = m_sections.find(name);
  if (it == m_sections.end())
    throw InputError(m_file + ": checkpoint has no section '" + name + "'");
  if (!std::holds_alternative<std::vector<T>>(it->second))
    throw InputError(m_file + ": checkpoint section '" + name + "' is not of type " + type);
  return std::get<std::vector<T>>(it->second);
}

const std::vector<double>& Checkpoint::f64(const std::string& n) const { return get<double>(n, "f64"); }
const std::vector<float>& Checkpoint::f32(const std::string& n) const { return get<float>(n, "f32"); }
const std::vector<std::int32_t>& Checkpoint::i32(const std::string& n) const {
  return get<std::int32_t>(n, "i32");
}
double Checkpoint::scalar(const std::string& name) const {
  const auto& v = f64(name);
  if (v.size() != 1) throw InputError(m_file + ": checkpoint section '" + name + "' is not a scalar");
  return v[0];
}

void Checkpoint::write(const std::string& path) const {
  std::string out(kMagic, sizeof kMagic);
  put_raw(out, kVersion);
  put_raw(out, std::uint64_t(m_sections.size()));
  for (const auto& [name, array] : m_sections) {
    put_raw(out, std::uint32_t(name.size()));
    out += name;
    put_raw(out, std::uint8_t(array.index()));
    std::visit(
        [&](const auto& v) {
          put_raw(out, std::uint64_t(v.size()));
          out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
        },
        array);
  }
  put_raw(out, fnv1a(out));
  write_file_atomically(path, out);
}

Checkpoint Checkpoint::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the checkpoint");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  if (data.size() < sizeof kMagic + 12 + 8 || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(path + ": not a rotorwake checkpoint");
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (stored != fnv1a(data.substr(0, data.size() - 8)))
    throw InputError(path + ": checkpoint is corrupted (checksum mismatch)");

  Checkpoint cp;
  cp.m_file = path;
  Cursor c{data, sizeof kMagic, path};
  const auto version = c.raw<std::uint32_t>();
  if (version != kVersion)
    throw InputError(path + ": checkpoint version " + std::to_string(version) + ", expected " +
                     std::to_string(kVersion));
  const auto sections = c.raw<std::uint64_t>();
  for (std::uint64_t s = 0; s < sections; ++s) {
    const auto len = c.raw<std::uint32_t>();
    if (len > 4096) throw InputError(path + ": checkpoint section name too long");
    std::string name(len, '\0');
    c.take(name.data(), len);
    const auto type = c.raw<std::uint8_t>();
    const auto count = c.raw<std::uint64_t>();
    switch (type) {
      case 0: cp.m_sections[name] = read_array<double>(c, count); break;
      case 1: cp.m_sections[name] = read_array<float>(c, count); break;
      case 2: cp.m_sections[name] = read_array<std::int32_t>(c, count); break;
      default: throw InputError(path + ": checkpoint section '" + name + "' has unknown type");
    }
  }
  if (c.pos != data.size() - 8) throw InputError(path + ": checkpoint has trailing bytes");
  return cp;
}

}  // namespace rw::coupling
