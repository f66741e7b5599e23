// interlock._interlock: the facade (interlock/interlock.h) for Python. The
// pure-Python package (python/interlock/) validates arguments, turns
// numbers into Fractions and wraps these results in dataclasses; here the
// library is called, with the GIL released while it works.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "convert.h"
#include "interlock/apps/note_text.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/check/certificate_check.h"
#include "interlock/interlock.h"
#include "interlock/io/assembly_loader.h"
#include "interlock/io/input_files.h"
#include "interlock/io/writers.h"
#include "interlock/pipeline/certificate_json.h"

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
void check_parts(const Indices& parts, std::size_t count) {
  for (std::size_t part : parts)
    if (part >= count) throw py::index_error("part index " + std::to_string(part) + " out of range");
}

// What partition and solve take, one dict from the pure-Python layer:
// motion, method, all, groups (part indices, the ground among them),
// stationary, check_certificates, threads, certificate.
struct Request {
  Motion motion;
  PartitionOptions options;

  SolveOptions solve_options() const {
    SolveOptions out;
    out.partition = options;
    return out;
  }
};

Request request_from(const py::dict& settings, std::size_t parts) {
  Request out{motion_named(settings["motion"].cast<std::string>()), default_partition_options()};
  PartitionOptions& options = out.options;
  options.method = method_named(settings["method"].cast<std::string>());
  options.all = settings["all"].cast<bool>();
  options.groups = settings["groups"].cast<std::vector<Indices>>();
  options.stationary = settings["stationary"].cast<Indices>();
  options.check_certificates = settings["check_certificates"].cast<bool>();
  options.threads = settings["threads"].cast<std::size_t>();
  options.certificate = settings["certificate"].cast<bool>();
  for (const Indices& group : options.groups) check_parts(group, parts);
  check_parts(options.stationary, parts);
  return out;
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

// Points, twists, rows: a list of tuples of Fractions.
template <class Row>
py::list fraction_rows(const std::vector<Row>& rows) {
  py::list out;
  for (const Row& row : rows) out.append(to_fractions(std::vector<Rational>(row.begin(), row.end())));
  return out;
}

// interlock-certificate/1 text; the pure-Python layer parses it.
py::object certificate_text(const Certificate& certificate, const ContactSet& contacts) {
  return py::str(certificate_json(certificate, contacts));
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
  out["certificate"] = answer.certificate ? certificate_text(*answer.certificate, contacts) : py::none();
  return out;
}

// The multi-handed answer: the motion field by part name (parts that move).
py::dict multi_hand_dict(const MultiHandSolve& run) {
  const Certificate& certificate = run.result.certificate;
  py::dict field;
  for (std::size_t part = 0; part < certificate.motion_field.size(); ++part)
    if (!is_zero(certificate.motion_field[part]))
      field[py::str(run.contacts.parts[part])] = to_fractions(certificate.motion_field[part]);
  py::dict out;
  out["result"] = to_string(run.answer);
  out["bound"] = to_string(run.bound);
  out["motion_field"] = field;
  out["bodies"] = certificate.bodies.size();
  out["lps"] = run.result.lps;
  out["seconds"] = run.seconds;
  out["contacts"] = py::cast(run.contacts);
  out["certificate"] =
      run.answer == MultiHandAnswer::undecided ? py::none() : certificate_text(certificate, run.contacts);
  return out;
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
      for (const PointPlane& plane : alternative)
        planes.append(py::make_tuple(to_fractions(plane.point), to_fractions(plane.normal)));
      alternatives.append(planes);
    }
    out.append(py::make_tuple(contact.moving, contact.fixed, alternatives));
  }
  return out;
}

py::list mesh_tuples(const Assembly& assembly) {
  py::list out;
  for (const PartMesh& mesh : assembly.parts)
    out.append(py::make_tuple(mesh.name, fraction_rows(mesh.vertices), mesh.faces));
  return out;
}

py::list polygon_tuples(const Assembly& assembly) {
  py::list out;
  for (const PolygonPart& polygon : assembly.polygons)
    out.append(py::make_tuple(polygon.name, fraction_rows(polygon.boundary)));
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

Assembly assembly_with(std::vector<Names> groups, Names fixed, std::string source) {
  Assembly out;
  out.groups = std::move(groups);
  out.fixed = std::move(fixed);
  out.source = std::move(source);
  return out;
}

Assembly mesh_assembly(std::vector<MeshInput> meshes, std::vector<Names> groups, Names fixed, std::string source) {
  Assembly out = assembly_with(std::move(groups), std::move(fixed), source);
  for (auto& mesh : meshes) {
    check_mesh(mesh);
    auto& [name, vertices, faces] = mesh;
    std::vector<Vec3> points;
    points.reserve(vertices.size());
    for (const Vector& v : vertices) points.push_back({v[0], v[1], v[2]});
    out.parts.push_back({name, std::move(points), std::move(faces), source});
  }
  return out;
}

// A voxel puzzle checked by the pure-Python layer (names, labels); here the
// grid's own invariants (voxel_grid.h).
Assembly voxel_assembly(VoxelGrid grid, std::vector<Names> groups, Names fixed, std::string source) {
  if (grid.cells.size() != grid.nx * grid.ny * grid.nz) throw py::value_error("cells do not fill nx * ny * nz");
  for (std::size_t cell : grid.cells)
    if (cell > grid.ids.size()) throw py::index_error("cell label " + std::to_string(cell) + " out of range");
  Assembly out = assembly_with(std::move(groups), std::move(fixed), std::move(source));
  out.voxels = std::move(grid);
  return out;
}

py::object voxel_tuple(const Assembly& assembly) {
  if (!assembly.voxels) return py::none();
  const VoxelGrid& grid = *assembly.voxels;
  return py::make_tuple(grid.nx, grid.ny, grid.nz, grid.ids, grid.cells);
}

// The Python class interlock.InputError (interlock/_errors.py), with the
// C++ error's parts as attributes.
void raise_input_error(const InputError& error) {
  static const py::object* type = new py::object(py::module_::import("interlock._errors").attr("InputError"));
  const py::object point = error.point().empty() ? py::object(py::none()) : py::object(to_fractions(error.point()));
  const py::object instance = (*type)(error.what(), error.file(), error.place(), error.problem(), point);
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
      .def("polygons", &polygon_tuples, "(name, points) per planar part")
      .def("voxels", &voxel_tuple, "(nx, ny, nz, ids, cells) of a voxel puzzle (cells x fastest), else None");
}

py::list halfspace_tuples(const std::vector<Halfspace>& halfspaces) {
  py::list out;
  for (const Halfspace& h : halfspaces) out.append(py::make_tuple(to_fractions(h.a), to_fraction(h.b)));
  return out;
}

void bind_polytopes(py::module_& m) {
  py::class_<PolytopesFile>(m, "Polytopes", "Polytopes in a domain (interlock.Polytopes wraps it).")
      .def_readonly("names", &PolytopesFile::names)
      .def_property_readonly("dimension", [](const PolytopesFile& input) { return input.problem.dimension; })
      .def("domain", [](const PolytopesFile& input) { return halfspace_tuples(input.problem.domain); })
      .def("polytopes", [](const PolytopesFile& input) {
        py::list out;
        for (const std::vector<Halfspace>& polytope : input.problem.polytopes) out.append(halfspace_tuples(polytope));
        return out;
      });
}

py::dict cells_dict(const CoveredCellsResult& result) {
  py::list cells;
  for (const CoveringSet& cell : result.maximal) cells.append(py::make_tuple(cell.cover, to_fractions(cell.point)));
  const CoveredCellsStats& stats = result.stats;
  py::dict counts;
  counts["candidates"] = stats.candidates;
  counts["lps"] = stats.lps;
  counts["pivots"] = stats.pivots;
  counts["empty"] = stats.empty;
  counts["pair_lps"] = stats.pair_lps;
  counts["covering_sets"] = stats.covering_sets;
  py::dict out;
  out["cells"] = cells;
  out["stats"] = counts;
  return out;
}

py::dict verdict_dict(const CertificateVerdict& verdict) {
  py::dict out;
  out["valid"] = verdict.valid;
  out["claim"] = verdict.claim;
  out["path"] = verdict.path;
  out["reason"] = verdict.reason;
  out["nodes"] = verdict.nodes;
  return out;
}

template <class Function>
auto without_gil(Function&& function) {
  py::gil_scoped_release release;
  return function();
}

void bind_functions(py::module_& m) {
  // Calls that return C++ values run without the GIL (pybind11 converts the
  // arguments before and the result after); those that build Python objects
  // release it around the library call only (without_gil).
  const py::call_guard<py::gil_scoped_release> released;
  m.def("read_contacts", &read_contacts, py::arg("path"), released);
  m.def(
      "parse_contacts", [](const std::string& text, const std::string& source) { return parse_contacts(text, source); },
      py::arg("text"), py::arg("source"), released);
  m.def(
      "read_assembly",
      [](const std::filesystem::path& path, std::optional<Rational> tolerance) {
        ReadOptions options;
        if (tolerance) options.tolerance = ToleranceOptions{*tolerance};
        return read_assembly(path, options);
      },
      py::arg("path"), py::arg("tolerance") = py::none(), released);
  m.def(
      "parse_assembly_json",
      [](const std::string& text, const std::string& source) { return parse_assembly_json(text, source, ""); },
      py::arg("text"), py::arg("source"), released);
  m.def("mesh_assembly", &mesh_assembly, py::arg("meshes"), py::arg("groups"), py::arg("fixed"), py::arg("source"));
  m.def(
      "voxel_assembly",
      [](std::size_t nx, std::size_t ny, std::size_t nz, Names ids, Indices cells, std::vector<Names> groups,
         Names fixed, std::string source) {
        VoxelGrid grid{nx, ny, nz, std::move(ids), std::move(cells)};
        return voxel_assembly(std::move(grid), std::move(groups), std::move(fixed), std::move(source));
      },
      py::arg("nx"), py::arg("ny"), py::arg("nz"), py::arg("ids"), py::arg("cells"), py::arg("groups"),
      py::arg("fixed"), py::arg("source"));
  m.def(
      "find_contacts",
      [](const Assembly& assembly, const std::string& bound) {
        ContactOptions options;
        options.bound = bound_named(bound);
        return find_contacts(assembly, options);
      },
      py::arg("assembly"), py::arg("bound"), released);
  m.def(
      "partition",
      [](const ContactSet& contacts, const py::dict& settings) {
        const Request request = request_from(settings, contacts.parts.size());
        const Partition answer = without_gil([&] { return partition(contacts, request.motion, request.options); });
        return partition_dict(answer, contacts);
      },
      py::arg("contacts"), py::arg("settings"));
  m.def(
      "solve",
      [](const Assembly& assembly, const py::dict& settings) {
        const Request request = request_from(settings, part_names(assembly).size());
        Partition answer = without_gil([&] { return solve(assembly, request.motion, request.solve_options()); });
        py::dict out = partition_dict(answer, answer.contacts);
        out["contacts"] = py::cast(std::move(answer.contacts));
        out["inner"] = answer.inner.parts.empty() ? py::none() : py::cast(std::move(answer.inner));
        return out;
      },
      py::arg("assembly"), py::arg("settings"));
  m.def(
      "partition_any_hands",
      [](const ContactSet& contacts, const py::dict& settings) {
        const Request request = request_from(settings, contacts.parts.size());
        return multi_hand_dict(
            without_gil([&] { return partition_any_hands(contacts, request.motion, request.options); }));
      },
      py::arg("contacts"), py::arg("settings"));
  m.def(
      "solve_any_hands",
      [](const Assembly& assembly, const py::dict& settings) {
        const Request request = request_from(settings, part_names(assembly).size());
        return multi_hand_dict(
            without_gil([&] { return solve_any_hands(assembly, request.motion, request.solve_options()); }));
      },
      py::arg("assembly"), py::arg("settings"));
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
  m.def("write_contacts", &write_contacts, py::arg("contacts"), py::arg("path"), released);
  m.def(
      "check_certificate",
      [](const std::string& text, const std::string& source) {
        return verdict_dict(without_gil([&] { return check_certificate(text, source); }));
      },
      py::arg("text"), py::arg("source"));
  m.def(
      "check_certificate_file",
      [](const std::string& path) { return verdict_dict(without_gil([&] { return check_certificate_file(path); })); },
      py::arg("path"));
  m.def("read_polytopes", &read_polytopes_file, py::arg("path"), released);
  m.def("parse_polytopes", &parse_polytopes, py::arg("text"), py::arg("source"), released);
  m.def(
      "covered_cells",
      [](const PolytopesFile& input, bool check_certificates, const std::string& source) {
        CoveredCellsOptions options;
        options.check_certificates = check_certificates;
        try {
          return cells_dict(without_gil([&] { return maximal_covering_sets(input.problem, options); }));
        } catch (const std::invalid_argument& error) {  // an unbounded domain, as `interlock cells` reports it
          throw InputError(source, "", error.what());
        }
      },
      py::arg("polytopes"), py::arg("check_certificates"), py::arg("source"));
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
  bind_polytopes(m);
  bind_functions(m);
}
