// chutedyn.Case: a case file read and changed by its keys.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "bindings.hpp"
#include "chutedyn/port/host/text_file.hpp"

namespace chutedyn::python {

using nlohmann::json;

namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  for (const char ch : key) {
    if (ch == '.') {
      parts.push_back(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  parts.push_back(part);
  for (const std::string& p : parts)
    if (p.empty()) throw std::out_of_range("'" + key + "': not a case key (an empty part)");
  return parts;
}

// An array index: digits only, below the array's size (or equal to it
// when appending is allowed).
bool array_index(const std::string& part, std::size_t size, bool append, std::size_t& index) {
  if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
    return false;
  index = static_cast<std::size_t>(std::strtoul(part.c_str(), nullptr, 10));
  return index < size || (append && index == size);
}

const json* find(const json& root, const std::vector<std::string>& parts) {
  const json* at = &root;
  for (const std::string& part : parts) {
    std::size_t i = 0;
    if (at->is_object()) {
      const auto it = at->find(part);
      if (it == at->end()) return nullptr;
      at = &*it;
    } else if (at->is_array() && array_index(part, at->size(), false, i)) {
      at = &(*at)[i];
    } else {
      return nullptr;
    }
  }
  return at;
}

void collect_keys(const json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      collect_keys(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array() && !j.empty() && (j[0].is_object() || j[0].is_array())) {
    // A list of objects (a wind sum's sources) is walked by index; a list
    // of numbers (a velocity) is one value.
    for (std::size_t i = 0; i < j.size(); ++i)
      collect_keys(j[i], prefix + "." + std::to_string(i), out);
  } else {
    out.push_back(prefix);
  }
}

}  // namespace

CaseObject::CaseObject(const std::string& path) : path_(path) {
  std::string error;
  if (!host::load_case(path, parsed_, error)) throw CaseError(error);
  std::string text;
  if (!port::host::read_text_file(path, text, error)) throw CaseError(error);
  root_ = json::parse(text);  // parsed without error by load_case above
}

const json& CaseObject::get(const std::string& key) const {
  const json* v = find(root_, split_key(key));
  if (v == nullptr) throw std::out_of_range("'" + key + "': not a key of " + path_);
  return *v;
}

bool CaseObject::contains(const std::string& key) const {
  try {
    return find(root_, split_key(key)) != nullptr;
  } catch (const std::out_of_range&) {
    return false;
  }
}

void CaseObject::set(const std::string& key, const json& value) {
  const std::vector<std::string> parts = split_key(key);
  json root = root_;
  json* at = &root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const bool last = k + 1 == parts.size();
    std::size_t i = 0;
    if (at->is_object()) {
      // A new member only at the end: a missing object on the way is a
      // misspelt key, not one to create.
      if (!last && !at->contains(parts[k]))
        throw std::out_of_range("'" + key + "': not a key of " + path_ + " ('" + parts[k] +
                                "' is not there)");
      at = &(*at)[parts[k]];
    } else if (at->is_array() && array_index(parts[k], at->size(), last, i)) {
      if (i == at->size()) at->push_back(json());
      at = &(*at)[i];
    } else {
      throw std::out_of_range("'" + key + "': not a key of " + path_);
    }
  }
  *at = value;
  reparse(root);
}

void CaseObject::reparse(const json& root) {
  host::Case c;
  std::string error;
  if (!host::parse_case(root.dump(), path_, c, error) || !host::load_case_tables(c, error))
    throw CaseError(error);
  root_ = root;
  parsed_ = std::move(c);
}

const host::Case& case_argument(const py::handle& arg, host::Case& storage) {
  if (py::isinstance<CaseObject>(arg)) return arg.cast<const CaseObject&>().parsed();
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(arg) && !py::isinstance(arg, os.attr("PathLike")))
    throw py::type_error("a case: a chutedyn.Case or the path of a case file");
  const std::string path = py::str(os.attr("fspath")(arg));
  std::string error;
  if (!host::load_case(path, storage, error)) throw CaseError(error);
  return storage;
}

py::object to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case json::value_t::number_float:
      return py::float_(j.get<double>());
    case json::value_t::string:
      return py::str(j.get<std::string>());
    case json::value_t::array: {
      py::list l;
      for (const json& e : j)
        l.append(to_python(e));
      return std::move(l);
    }
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it)
        d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default:
      return py::none();
  }
}

json to_json(const py::handle& v, const std::string& key) {
  if (v.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    // Beyond 64 bits a number is refused as the reader refuses 1e400.
    try {
      return v.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw CaseError(key + ": an integer beyond 64 bits");
    }
  }
  // numpy's arrays and scalars: as the Python values tolist() gives.
  if (!py::isinstance<py::float_>(v) && !py::isinstance<py::str>(v) &&
      !py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v) && py::hasattr(v, "tolist"))
    return to_json(v.attr("tolist")(), key);
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    // JSON has no NaN or infinity: the case file could not hold it.
    if (!std::isfinite(x)) throw CaseError(key + ": not a finite number");
    return x;
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    json o = json::object();
    for (const auto& item : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first)) throw CaseError(key + ": a key that is not a str");
      const std::string k = item.first.cast<std::string>();
      o[k] = to_json(item.second, key + "." + k);
    }
    return o;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    json a = json::array();
    std::size_t i = 0;
    for (const py::handle e : v)
      a.push_back(to_json(e, key + "." + std::to_string(i++)));
    return a;
  }
  throw CaseError(key + ": a " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                  " is not a value a case file can hold");
}

void bind_case(py::module_& m) {
  py::class_<CaseObject>(m, "Case", "A case file, its values read and changed by key")
      .def(py::init([](const py::object& path) {
             const py::module_ os = py::module_::import("os");
             return CaseObject(py::str(os.attr("fspath")(path)));
           }),
           py::arg("path"))
      .def_property_readonly("path", &CaseObject::path)
      .def_property_readonly("name", [](const CaseObject& c) { return c.parsed().name; })
      .def("__getitem__",
           [](const CaseObject& c, const std::string& key) {
             try {
               return to_python(c.get(key));
             } catch (const std::out_of_range& e) {
               throw py::key_error(e.what());
             }
           })
      .def("__setitem__",
           [](CaseObject& c, const std::string& key, const py::object& value) {
             const json j = to_json(value, key);
             try {
               c.set(key, j);
             } catch (const std::out_of_range& e) {
               throw py::key_error(e.what());
             }
           })
      .def("__contains__", &CaseObject::contains)
      .def("keys",
           [](const CaseObject& c) {
             std::vector<std::string> keys;
             collect_keys(c.root(), "", keys);
             return keys;
           })
      .def("to_json", [](const CaseObject& c) { return c.root().dump(2); })
      .def("__copy__", [](const CaseObject& c) { return CaseObject(c); })
      .def("__deepcopy__", [](const CaseObject& c, const py::object&) { return CaseObject(c); })
      .def("copy", [](const CaseObject& c) { return CaseObject(c); });
}

}  // namespace chutedyn::python
