// interlock._interlock: the facade (interlock/interlock.h) for Python. The
// pure-Python package (python/interlock/) validates arguments, turns
// numbers into Fractions and wraps these results in dataclasses; here the
// library is called, with the GIL released while it works.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convert.h"
#include "interlock/apps/note_text.h"
#include "interlock/interlock.h"
#include "interlock/io/assembly_loader.h"
#include "interlock/io/input_files.h"
#include "interlock/io/writers.h"

namespace py = pybind11;

namespace interlock::python {
namespace {

using Names = std::vector<std::string>;
using Indices = std::vector<std::size_t>;

Motion motion_named(const std::string& name) {
  if (name == "translation") return Motion::translation;
  if (name == "rigid") return Motion::rigid;
  throw py::value_error("unknown motion \"" + name + "\" (translation or rigid)");
}

PartitionMethod method_named(const std::string& name) {
  const std::optional<PartitionMethod> method = parse_partition_method(name);
  if (!method) throw py::value_error("unknown method \"" + name + "\" (auto, mcc, sides or subsets)");
  return *method;
}

ContactBound bound_named(const std::string& name) {
  if (name == "outer") return ContactBound::outer;
  if (name == "inner") return ContactBound::inner;
  throw py::value_error("unknown bound \"" + name + "\" (outer or inner)");
}

// The pure-Python layer checks its arguments; these checks keep the
// extension itself from indexing out of range whoever calls it.
void check_parts(const std::vector<Indices>& groups, const Indices& stationary, std::size_t parts) {
  for (const Indices& group : groups)
    for (std::size_t part : group)
      if (part >= parts) throw py::index_error("part index " + std::to_string(part) + " out of range");
  for (std::size_t part : stationary)
    if (part >= parts) throw py::index_error("part index " + std::to_string(part) + " out of range");
}

// The options partition and solve share.
PartitionOptions partition_options(std::size_t parts, const std::string& method, bool all, std::vector<Indices> groups,
                                   Indices stationary, bool check_certificates, std::size_t threads) {
  check_parts(groups, stationary, parts);
  PartitionOptions options;
  options.method = method_named(method);
  options.all = all;
  options.groups = std::move(groups);
  options.stationary = std::move(stationary);
  options.check_certificates = check_certificates;
  options.threads = threads;
  return options;
}

py::dict stats_dict(const PartitionStats& stats) {
  py::dict out;
  out["bodies"] = stats.bodies;
  out["locked"] = stats.locked;
  out["pairs"] = stats.pairs;
  out["constraints"] = stats.constraints;
  out["charts"] = stats.charts;
  out["candidates"] = stats.candidates;
  out["lps"] = stats.lps;
  out["pivots"] = stats.pivots;
  out["covering_sets"] = stats.covering_sets;
  out["pruned"] = stats.pruned;
  out["strongly_connected"] = stats.strongly_connected;
  out["lock_hits"] = stats.lock_hits;
  out["containment_checks"] = stats.containment_checks;
  out["abandoned_attempts"] = stats.abandoned_attempts;
  out["abandoned_work"] = stats.abandoned_work;
  out["seconds"] = stats.seconds;
  out["dbg_seconds"] = stats.dbg_seconds;
  return out;
}

Names names_of(const ContactSet& contacts, const Indices& parts) {
  Names out;
  for (std::size_t part : parts) out.push_back(contacts.parts.at(part));
  return out;
}

// Everything but the contact sets, which the caller adds (they are moved out).
py::dict partition_dict(const Partition& answer, const ContactSet& contacts) {
  py::dict out;
  out["result"] = to_string(answer.result);
  out["subset"] = answer.subset;
  out["twist"] = to_fractions(answer.twist);
  out["bound"] = to_string(answer.bound);
  out["method"] = to_string(answer.method);
  out["stats"] = stats_dict(answer.stats);
  py::list separations;
  for (const Separation& separation : answer.separations)
    separations.append(py::make_tuple(names_of(contacts, separation.subset), to_fractions(separation.twist)));
  out["separations"] = separations;
  out["tried_subset"] = answer.tried_subset;
  out["tried_twist"] = to_fractions(answer.tried_twist);
  out["violated_contacts"] = answer.violated_contacts;
  out["violated_unions"] = answer.violated_unions;
  out["segment_contacts"] = answer.segment_contacts;
  out["contact_seconds"] = answer.contact_seconds;
  out["partition_seconds"] = answer.partition_seconds;
  return out;
}

py::tuple point_plane_tuple(const Vector& point, const Vector& normal) {
  return py::make_tuple(to_fractions(point), to_fractions(normal));
}

py::list contact_tuples(const ContactSet& contacts) {
  py::list out;
  for (const Contact& contact : contacts.contacts)
    out.append(
        py::make_tuple(contact.moving, contact.fixed, to_fractions(contact.point), to_fractions(contact.normal)));
  return out;
}

py::list union_tuples(const ContactSet& contacts) {
  py::list out;
  for (const UnionContact& contact : contacts.union_contacts) {
    py::list alternatives;
    for (const std::vector<PointPlane>& alternative : contact.alternatives) {
      py::list planes;
      for (const PointPlane& plane : alternative) planes.append(point_plane_tuple(plane.point, plane.normal));
      alternatives.append(planes);
    }
    out.append(py::make_tuple(contact.moving, contact.fixed, alternatives));
  }
  return out;
}

py::list mesh_tuples(const Assembly& assembly) {
  py::list out;
  for (const PartMesh& mesh : assembly.parts) {
    py::list vertices;
    for (const Vector& vertex : mesh.vertices) vertices.append(to_fractions(vertex));
    out.append(py::make_tuple(mesh.name, vertices, mesh.faces));
  }
  return out;
}

py::list polygon_tuples(const Assembly& assembly) {
  py::list out;
  for (const PolygonPart& polygon : assembly.polygons) {
    py::list points;
    for (const Vector& point : polygon.boundary) points.append(to_fractions(point));
    out.append(py::make_tuple(polygon.name, points));
  }
  return out;
}

const char* kind_of(const Assembly& assembly) {
  if (assembly.voxels) return "voxels";
  return assembly.ambient == 2 ? "polygons" : "meshes";
}

using MeshInput = std::tuple<std::string, std::vector<Vector>, std::vector<Indices>>;

// Meshes checked by the pure-Python layer (with places for its messages:
// faces of at least 3 vertices, only used vertices, unique names, known
// groups); here only what would index out of range.
void check_mesh(const MeshInput& mesh) {
  const auto& [name, vertices, faces] = mesh;
  for (const Vector& vertex : vertices)
    if (vertex.size() != 3) throw py::value_error(name + ": a vertex without 3 coordinates");
  for (const Indices& face : faces)
    for (std::size_t index : face)
      if (index >= vertices.size()) throw py::index_error(name + ": vertex index out of range");
}

Assembly mesh_assembly(std::vector<MeshInput> meshes, std::vector<Names> groups, Names fixed, std::string source) {
  Assembly out;
  out.ambient = 3;
  for (auto& mesh : meshes) {
    check_mesh(mesh);
    auto& [name, vertices, faces] = mesh;
    out.parts.push_back({name, std::move(vertices), std::move(faces), source});
  }
  out.groups = std::move(groups);
  out.fixed = std::move(fixed);
  out.source = std::move(source);
  return out;
}

// The Python class interlock.InputError (interlock/_errors.py), with the
// C++ error's parts as attributes.
void raise_input_error(const InputError& error) {
  static const py::object* type = new py::object(py::module_::import("interlock._errors").attr("InputError"));
  const py::object instance = (*type)(error.what(), error.file(), error.place(), error.problem());
  PyErr_SetObject(type->ptr(), instance.ptr());
}

void bind_contact_set(py::module_& m) {
  py::class_<ContactSet>(m, "ContactSet", "Contacts as the engine reads them (interlock.ContactSet wraps it).")
      .def_readonly("ambient", &ContactSet::ambient)
      .def_readonly("parts", &ContactSet::parts)
      .def("contacts", &contact_tuples, "(moving, fixed, point, normal) per regular contact; parts as indices")
      .def("union_contacts", &union_tuples, "(moving, fixed, [[(point, normal), ...], ...]) per union contact")
      .def(
          "counts",
          [](const ContactSet& contacts) {
            std::vector<std::pair<std::string, std::size_t>> out;
            if (contacts.explanation) out = contacts.explanation->counts;
            return out;
          },
          "The contact analysis' named counts, in report order (empty for contacts from a file)")
      .def(
          "notes",
          [](const ContactSet& contacts) {
            return contacts.explanation ? note_lines(contacts.explanation->notes) : Names{};
          },
          "The contact analysis' repairs and assumptions, one line each")
      .def(
          "to_json",
          [](const ContactSet& contacts, const std::string& description) {
            return contacts_json(contacts, description);
          },
          py::arg("description") = "", "The contacts as an interlock-contacts/1 document, exact");
}

void bind_assembly(py::module_& m) {
  py::class_<Assembly>(m, "Assembly", "Parts before contact analysis (interlock.Assembly wraps it).")
      .def_readonly("ambient", &Assembly::ambient)
      .def_readonly("groups", &Assembly::groups)
      .def_readonly("fixed", &Assembly::fixed)
      .def_property_readonly("notes", [](const Assembly& assembly) { return note_lines(assembly.notes); })
      .def_readonly("source", &Assembly::source)
      .def_readonly("tolerance", &Assembly::tolerance)
      .def_property_readonly("parts", [](const Assembly& assembly) { return part_names(assembly); })
      .def_property_readonly("kind", &kind_of)
      .def("meshes", &mesh_tuples, "(name, vertices, faces) per mesh part")
      .def("polygons", &polygon_tuples, "(name, points) per planar part");
}

template <class Function>
auto without_gil(Function&& function) {
  py::gil_scoped_release release;
  return function();
}

void bind_functions(py::module_& m) {
  m.def(
      "read_contacts",
      [](const std::filesystem::path& path) { return without_gil([&] { return read_contacts(path); }); },
      py::arg("path"));
  m.def(
      "parse_contacts",
      [](const std::string& text, const std::string& source) {
        return without_gil([&] { return parse_contacts(text, source); });
      },
      py::arg("text"), py::arg("source"));
  m.def(
      "read_assembly",
      [](const std::filesystem::path& path, std::optional<Rational> tolerance) {
        ReadOptions options;
        if (tolerance) options.tolerance = ToleranceOptions{*tolerance};
        return without_gil([&] { return read_assembly(path, options); });
      },
      py::arg("path"), py::arg("tolerance") = py::none());
  m.def(
      "parse_assembly_json",
      [](const std::string& text, const std::string& source) {
        return without_gil([&] { return parse_assembly_json(text, source, ""); });
      },
      py::arg("text"), py::arg("source"));
  m.def("mesh_assembly", &mesh_assembly, py::arg("meshes"), py::arg("groups"), py::arg("fixed"), py::arg("source"));
  m.def(
      "find_contacts",
      [](const Assembly& assembly, const std::string& bound) {
        ContactOptions options;
        options.bound = bound_named(bound);
        return without_gil([&] { return find_contacts(assembly, options); });
      },
      py::arg("assembly"), py::arg("bound"));
  m.def(
      "partition",
      [](const ContactSet& contacts, const std::string& motion, const std::string& method, bool all,
         std::vector<Indices> groups, Indices stationary, bool check_certificates, std::size_t threads) {
        const PartitionOptions options = partition_options(contacts.parts.size(), method, all, std::move(groups),
                                                           std::move(stationary), check_certificates, threads);
        const Motion kind = motion_named(motion);
        const Partition answer = without_gil([&] { return partition(contacts, kind, options); });
        return partition_dict(answer, contacts);
      },
      py::arg("contacts"), py::arg("motion"), py::arg("method"), py::arg("all"), py::arg("groups"),
      py::arg("stationary"), py::arg("check_certificates"), py::arg("threads"));
  m.def(
      "solve",
      [](const Assembly& assembly, const std::string& motion, const std::string& method, bool all,
         std::vector<Indices> groups, Indices stationary, bool check_certificates, std::size_t threads) {
        SolveOptions options;
        options.partition = partition_options(part_names(assembly).size(), method, all, std::move(groups),
                                              std::move(stationary), check_certificates, threads);
        const Motion kind = motion_named(motion);
        Partition answer = without_gil([&] { return solve(assembly, kind, options); });
        py::dict out = partition_dict(answer, answer.contacts);
        out["contacts"] = py::cast(std::move(answer.contacts));
        out["inner"] = answer.inner.parts.empty() ? py::none() : py::cast(std::move(answer.inner));
        return out;
      },
      py::arg("assembly"), py::arg("motion"), py::arg("method"), py::arg("all"), py::arg("groups"),
      py::arg("stationary"), py::arg("check_certificates"), py::arg("threads"));
  m.def(
      "verify",
      [](const ContactSet& contacts, const std::string& motion, const Names& subset,
         const std::vector<Rational>& twist) {
        const Motion kind = motion_named(motion);
        const Verification check = without_gil([&] { return verify(contacts, kind, subset, twist); });
        py::dict out;
        out["valid"] = check.valid;
        out["violated"] = check.violated;
        out["violated_unions"] = check.violated_unions;
        out["zero_twist"] = check.zero_twist;
        out["contacts_checked"] = check.contacts_checked;
        return out;
      },
      py::arg("contacts"), py::arg("motion"), py::arg("subset"), py::arg("twist"));
  m.def(
      "write_contacts",
      [](const ContactSet& contacts, const std::filesystem::path& path) {
        without_gil([&] { write_contacts(contacts, path); });
      },
      py::arg("contacts"), py::arg("path"));
  m.def(
      "parse_rational", [](const std::string& text) { return parse_rational(text); }, py::arg("text"),
      "The exact value of \"1/3\", \"2e-5\", \"0.1\" (1/10), ...; ValueError for anything else");
  m.def("twist_components", [](int ambient, const std::string& motion) {
    return MotionSpace{ambient, motion_named(motion)}.component_names();
  });
}

}  // namespace
}  // namespace interlock::python

PYBIND11_MODULE(_interlock, m) {
  using namespace interlock::python;
  m.doc() = "interlock's C++ facade; use the package interlock, not this module.";
  m.attr("__version__") = INTERLOCK_VERSION;
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const interlock::InputError& error) {
      raise_input_error(error);
    }
  });
  bind_contact_set(m);
  bind_assembly(m);
  bind_functions(m);
}
