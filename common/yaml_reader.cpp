#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "error.hpp"

namespace rw::input {

bool Bound::admits(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bound::describe() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "a finite number";
  if (hi_inf && lo == 0.0) return lo_open ? "a positive number" : "a non-negative number";
  if (hi_inf) return std::string("a number ") + (lo_open ? "> " : ">= ") + format_number(lo);
  if (lo_inf) return std::string("a number ") + (hi_open ? "< " : "<= ") + format_number(hi);
  return "a number in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " +
         format_number(hi) + (hi_open ? ")" : "]");
}

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

namespace {

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string describe_node(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  return "something else";
}

std::string mark_text(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

void ResolvedNode::write(std::ostream& out, int indent) const {
  const std::string pad(indent, ' ');
  for (const auto& e : entries) {
    if (e.map) {
      out << pad << e.key << ":" << (e.comment.empty() ? "" : "  # " + e.comment) << "\n";
      e.map->write(out, indent + 2);
    } else if (e.is_sequence) {
      out << pad << e.key << ":" << (e.items.empty() ? " []" : "") << "\n";
      for (const auto& item : e.items) {
        std::ostringstream body;
        item->write(body, indent + 4);
        std::string text = body.str();
        // First line of each item carries the "- " marker.
        if (text.size() >= std::size_t(indent + 4)) text.replace(indent + 2, 2, "- ");
        out << text;
      }
    } else {
      out << pad << e.key << ": " << e.scalar << (e.comment.empty() ? "" : "  # " + e.comment)
          << "\n";
    }
  }
}

YAML::Node load_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open the case file");
  } catch (const YAML::ParserException& e) {
    throw InputError(mark_text(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node load_string(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(mark_text(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment, Document& doc) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const YAML::Node value = load_string(assignment.substr(eq + 1), "--set " + assignment);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError("--set " + assignment + ": empty key in '" + path + "'");
    keys.push_back(k);
  }
  // yaml-cpp nodes are handles: descend by reassigning a handle, creating maps as needed.
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (node[keys[i]].IsDefined() && !node[keys[i]].IsNull() && !node[keys[i]].IsMap())
      throw InputError("--set " + assignment + ": '" + keys[i] + "' is not a map");
    if (!node[keys[i]].IsDefined() || node[keys[i]].IsNull()) node[keys[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[keys[i]]);
  }
  node[keys.back()] = value;
  doc.overrides[path] = "--set " + assignment;
}

MapReader::MapReader(YAML::Node node, std::string path, std::shared_ptr<Document> doc,
                     std::shared_ptr<ResolvedNode> out)
    : m_node(std::move(node)), m_path(std::move(path)), m_doc(std::move(doc)), m_out(std::move(out)) {}

MapReader MapReader::root(YAML::Node node, std::shared_ptr<Document> doc) {
  if (!node.IsMap())
    throw InputError(doc->file + ": expected a map of sections at the top level, found " +
                     describe_node(node));
  auto out = doc->resolved;
  return MapReader(node, "", std::move(doc), std::move(out));
}

std::string MapReader::key_path(const std::string& key) const {
  return m_path.empty() ? key : (key.empty() ? m_path : m_path + "." + key);
}

std::string MapReader::where(const std::string& key) const {
  const auto ov = m_doc->overrides.find(key_path(key));
  if (ov != m_doc->overrides.end()) return ov->second;
  if (!key.empty()) {
    for (auto it = m_node.begin(); it != m_node.end(); ++it)
      if (it->first.Scalar() == key) {
        const YAML::Mark value_mark = it->second.Mark();
        return mark_text(m_doc->file, value_mark.is_null() ? it->first.Mark() : value_mark);
      }
  }
  return mark_text(m_doc->file, m_node.Mark());
}

void MapReader::fail(const std::string& key, const std::string& expected,
                     const std::string& found) const {
  throw InputError(where(key) + ": " + key_path(key) + ": expected " + expected + ", found " + found);
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node n = lookup(key);
  return n.IsDefined() && !n.IsNull();
}

YAML::Node MapReader::lookup(const std::string& key) const {
  for (auto it = m_node.begin(); it != m_node.end(); ++it)
    if (it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

void MapReader::note_read(const std::string& key) { m_read->push_back(key); }

void MapReader::record(const std::string& key, std::string value, std::string comment) {
  ResolvedNode::Entry e;
  e.key = key;
  e.scalar = std::move(value);
  e.comment = std::move(comment);
  m_out->entries.push_back(std::move(e));
}

YAML::Node MapReader::scalar_node(const std::string& key, const std::string& expected) const {
  const YAML::Node n = lookup(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsScalar()) fail(key, expected, describe_node(n));
  return n;
}

void MapReader::missing(const std::string& key, const std::string& expected) const {
  throw InputError(where() + ": " + (m_path.empty() ? "case" : m_path) +
                   ": missing required key '" + key + "' (" + expected + ")");
}

template <class T>
T MapReader::scalar(const std::string& key, const std::string& expected,
                    const std::optional<T>& fallback) {
  note_read(key);
  const YAML::Node n = scalar_node(key, expected);
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) missing(key, expected);
    return *fallback;
  }
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(key, expected, describe_node(n));
  }
}

double MapReader::number(const std::string& key, Unit u, Bound b, std::optional<double> fallback) {
  const std::string expected = b.describe() + (u.label[0] ? std::string(" (") + u.label + ")" : "");
  const double v = scalar<double>(key, expected, fallback);
  if (!b.admits(v)) fail(key, expected, format_number(v));
  record(key, format_number(v), u.label);
  return v * u.to_si;
}

int MapReader::integer(const std::string& key, int lo, int hi, std::optional<int> fallback) {
  const std::string expected =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const long v = scalar<long>(key, expected, fallback ? std::optional<long>(*fallback) : std::nullopt);
  if (v < lo || v > hi) fail(key, expected, std::to_string(v));
  record(key, std::to_string(v), "");
  return int(v);
}

bool MapReader::flag(const std::string& key, std::optional<bool> fallback) {
  const bool v = scalar<bool>(key, "true or false", fallback);
  record(key, v ? "true" : "false", "");
  return v;
}

std::string MapReader::text(const std::string& key, std::optional<std::string> fallback) {
  const std::string v = scalar<std::string>(key, "a string", fallback);
  record(key, quote(v), "");
  return v;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices,
                              std::optional<std::string> fallback) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string v = scalar<std::string>(key, "one of " + list, fallback);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    const std::string hint = closest_match(v, choices);
    fail(key, "one of " + list, "'" + v + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  record(key, v, "one of " + list);
  return v;
}

std::vector<double> MapReader::numbers(const std::string& key, Unit u, Bound b,
                                       std::optional<std::vector<double>> fallback) {
  note_read(key);
  const std::string expected =
      "a list of " + b.describe() + (u.label[0] ? std::string(" (") + u.label + ")" : "");
  const YAML::Node n = lookup(key);
  std::vector<double> v;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) missing(key, expected);
    v = *fallback;
  } else {
    if (!n.IsSequence()) fail(key, expected, describe_node(n));
    for (std::size_t i = 0; i < n.size(); ++i) {
      double x;
      try {
        x = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, expected, describe_node(n[i]) + " at item " + std::to_string(i + 1));
      }
      if (!b.admits(x)) fail(key, expected, format_number(x) + " at item " + std::to_string(i + 1));
      v.push_back(x);
    }
  }
  std::string text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + format_number(v[i]);
  record(key, text + "]", u.label);
  for (auto& x : v) x *= u.to_si;
  return v;
}

std::string MapReader::existing_file(const std::string& key, const std::string& base_dir,
                                     const std::string& what) {
  note_read(key);
  const YAML::Node n = scalar_node(key, what);
  if (!n.IsDefined() || n.IsNull()) missing(key, what);
  const std::filesystem::path given = n.Scalar();
  const std::filesystem::path full =
      std::filesystem::weakly_canonical(given.is_absolute() ? given : base_dir / given);
  if (!std::filesystem::is_regular_file(full))
    fail(key, what, "'" + given.string() + "', which does not exist (looked for " + full.string() + ")");
  record(key, quote(full.string()), "");
  return full.string();
}

std::vector<std::string> MapReader::texts(const std::string& key,
                                          std::optional<std::vector<std::string>> fallback) {
  note_read(key);
  const YAML::Node n = lookup(key);
  std::vector<std::string> v;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) missing(key, "a list of strings");
    v = *fallback;
  } else {
    if (!n.IsSequence()) fail(key, "a list of strings", describe_node(n));
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar())
        fail(key, "a list of strings", describe_node(n[i]) + " at item " + std::to_string(i + 1));
      v.push_back(n[i].Scalar());
    }
  }
  std::string text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + quote(v[i]);
  record(key, text + "]", "");
  return v;
}

MapReader MapReader::map(const std::string& key) {
  note_read(key);
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull())
    throw InputError(where() + ": " + (m_path.empty() ? "case" : m_path) +
                     ": missing required section '" + key + "'");
  if (!n.IsMap()) fail(key, "a map", describe_node(n));
  ResolvedNode::Entry e;
  e.key = key;
  e.map = std::make_shared<ResolvedNode>();
  m_out->entries.push_back(e);
  return MapReader(n, key_path(key), m_doc, e.map);
}

MapReader MapReader::map_or_empty(const std::string& key) {
  note_read(key);
  YAML::Node n = lookup(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) fail(key, "a map", describe_node(n));
  if (!n.IsDefined() || n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  ResolvedNode::Entry e;
  e.key = key;
  e.map = std::make_shared<ResolvedNode>();
  m_out->entries.push_back(e);
  return MapReader(n, key_path(key), m_doc, e.map);
}

std::vector<MapReader> MapReader::maps(const std::string& key, bool required) {
  note_read(key);
  const YAML::Node n = lookup(key);
  ResolvedNode::Entry e;
  e.key = key;
  e.is_sequence = true;
  std::vector<MapReader> items;
  if (!n.IsDefined() || n.IsNull()) {
    if (required)
      throw InputError(where() + ": " + m_path + ": missing required list '" + key + "'");
  } else {
    if (!n.IsSequence()) fail(key, "a list of maps", describe_node(n));
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsMap())
        fail(key, "a list of maps", describe_node(n[i]) + " at item " + std::to_string(i + 1));
      e.items.push_back(std::make_shared<ResolvedNode>());
      items.emplace_back(n[i], key_path(key) + "[" + std::to_string(i) + "]", m_doc, e.items.back());
    }
  }
  m_out->entries.push_back(std::move(e));
  return items;
}

void MapReader::finish() const {
  std::vector<std::string> known(m_read->begin(), m_read->end());
  for (auto it = m_node.begin(); it != m_node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string hint = closest_match(key, known);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    const bool overridden = m_doc->overrides.count(key_path(key)) > 0;
    throw InputError((overridden ? where(key) : mark_text(m_doc->file, it->first.Mark())) + ": " +
                     key_path(key) + ": unknown key" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                     " (known here: " + list + ")");
  }
}

}  // namespace rw::input
