// lagat._lagat: the solve stage's solvers, the validator and the SVG renderer for
// Python (pybind11), on the same libraries as the binaries. The package's
// __init__.py adds the model lookup and the documented entry points; docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "lagat/gen/agents.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/gen/random.hpp"
#include "lagat/guidance/action_model.hpp"
#include "lagat/guidance/solve_mode.hpp"
#include "lagat/guidance/solve_runner.hpp"
#include "lagat/inference/open_policy.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/model_spec/model_catalog.hpp"
#include "lagat/render/result_report.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

using lagat::Cell;
using lagat::Grid;

// How coordinate pairs read: "rc" (row, col), numpy's and POGEMA's order, or "xy"
// (x = column, y = row), MovingAI's and lacam3's.
enum class Coords { kRowCol, kXY };

Coords parse_coords(const std::string& s) {
  if (s == "rc") return Coords::kRowCol;
  if (s == "xy") return Coords::kXY;
  throw py::value_error("coords must be 'rc' (row, col) or 'xy' (x = column, y = row), not '" + s +
                        "'");
}

const char* coords_name(Coords c) { return c == Coords::kRowCol ? "rc" : "xy"; }

std::string describe_pair(Coords c, int a, int b) {
  return "(" + std::to_string(a) + ", " + std::to_string(b) + ")" +
         (c == Coords::kRowCol ? " (row, col)" : " (x, y)");
}

Cell to_cell(Coords c, long long a, long long b) {
  return c == Coords::kRowCol ? Cell{static_cast<int>(b), static_cast<int>(a)}
                              : Cell{static_cast<int>(a), static_cast<int>(b)};
}

// The inverse of to_cell: `cell` as the pair the convention reads.
std::pair<int, int> pair_of(Coords c, const Cell& cell) {
  return c == Coords::kRowCol ? std::pair<int, int>{cell.y, cell.x}
                              : std::pair<int, int>{cell.x, cell.y};
}

void check_file(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec)) return;
  errno = ENOENT;
  PyErr_SetFromErrnoWithFilename(PyExc_FileNotFoundError, path.string().c_str());
  throw py::error_already_set();
}

void write_text(const fs::path& path, const std::string& text) {
  try {
    lagat::write_file_atomically(path.string(), text);
  } catch (const lagat::Error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
}

// --- Grid -----------------------------------------------------------------

std::shared_ptr<Grid> grid_from_array(const py::array& a, const std::string& name) {
  if (a.ndim() != 2)
    throw py::value_error("Grid: expected a 2-D array (rows x columns, True = obstacle), got " +
                          std::to_string(a.ndim()) + " dimensions");
  const auto kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
    throw py::value_error("Grid: expected a bool (or 0/1 numeric) array, got dtype " +
                          std::string(py::str(a.dtype())));
  const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
  if (h == 0 || w == 0) throw py::value_error("Grid: the array is empty");
  const auto cells = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  auto r = cells.unchecked<2>();
  std::vector<bool> free(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = r(y, x);
      if (v != 0.0 && v != 1.0)
        throw py::value_error("Grid: cell (" + std::to_string(y) + ", " + std::to_string(x) +
                              ") (row, col) is " + py::str(py::float_(v)).cast<std::string>() +
                              "; obstacle grids hold 0/False (free) and 1/True (obstacle)");
      free[static_cast<size_t>(y) * w + x] = v == 0.0;
    }
  return std::make_shared<Grid>(w, h, free, name);
}

py::array_t<bool> obstacles_of(const Grid& g) {
  py::array_t<bool> out({g.height(), g.width()});
  auto m = out.mutable_unchecked<2>();
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) m(y, x) = !g.is_free(x, y);
  return out;
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> out;
  for (const auto& l : lagat::gen::builtin_layouts()) out.push_back(l.name);
  return out;
}

// --- Instance -------------------------------------------------------------

struct PyInstance {
  lagat::Instance ins;
  Coords coords = Coords::kRowCol;
};

std::vector<Cell> read_cells(const py::handle& obj, const char* what, const Grid& g, Coords c) {
  const auto a = py::array::ensure(obj);
  if (!a) throw py::value_error(std::string(what) + ": expected an (N, 2) integer array");
  const auto kind = a.dtype().kind();
  if (a.ndim() != 2 || a.shape(1) != 2 || (kind != 'i' && kind != 'u'))
    throw py::value_error(std::string(what) + ": expected an (N, 2) integer array of " +
                          (c == Coords::kRowCol ? "(row, col)" : "(x, y)") + " pairs, got shape " +
                          std::string(py::str(py::tuple(py::cast(
                              std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))) +
                          " dtype " + std::string(py::str(a.dtype())));
  const auto v = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  auto r = v.unchecked<2>();
  std::vector<Cell> out;
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    const Cell cell = to_cell(c, r(i, 0), r(i, 1));
    const std::string where =
        std::string(what) + "[" + std::to_string(i) +
        "] = " + describe_pair(c, static_cast<int>(r(i, 0)), static_cast<int>(r(i, 1)));
    if (!g.in_bounds(cell.x, cell.y))
      throw py::value_error(where + " is outside the " + std::to_string(g.height()) + " x " +
                            std::to_string(g.width()) + " (rows x columns) grid");
    if (!g.is_free(cell.x, cell.y)) throw py::value_error(where + " is an obstacle");
    out.push_back(cell);
  }
  return out;
}

lagat::Config to_config(const Grid& g, const std::vector<Cell>& cells) {
  lagat::Config q;
  for (const Cell& c : cells) q.push_back(g.vertex(c));
  return q;
}

PyInstance make_instance(std::shared_ptr<Grid> grid, const py::handle& starts,
                         const py::handle& goals, const std::string& coords) {
  PyInstance p;
  p.coords = parse_coords(coords);
  const std::vector<Cell> s = read_cells(starts, "starts", *grid, p.coords);
  const std::vector<Cell> t = read_cells(goals, "goals", *grid, p.coords);
  if (s.size() != t.size())
    throw py::value_error("Instance: " + std::to_string(s.size()) + " starts but " +
                          std::to_string(t.size()) + " goals");
  if (s.empty()) throw py::value_error("Instance: no agents");
  p.ins.grid = grid;
  p.ins.starts = to_config(*grid, s);
  p.ins.goals = to_config(*grid, t);
  lagat::check_instance(p.ins, "Instance");
  return p;
}

py::array_t<long long> pairs_of(Coords c, const std::vector<Cell>& cells) {
  py::array_t<long long> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  auto m = out.mutable_unchecked<2>();
  for (size_t i = 0; i < cells.size(); ++i) std::tie(m(i, 0), m(i, 1)) = pair_of(c, cells[i]);
  return out;
}

std::shared_ptr<Grid> grid_of(const PyInstance& p) {
  return std::const_pointer_cast<Grid>(p.ins.grid);
}

// paths[t][i] = agent i's pair at timestep t, as the instance's coords read.
std::vector<std::vector<Cell>> read_paths(const PyInstance& p, const py::handle& obj) {
  const auto a = py::array::ensure(obj);
  const int n = p.ins.num_agents();
  if (!a || a.ndim() != 3 || a.shape(1) != n || a.shape(2) != 2 ||
      (a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw py::value_error("paths: expected a (T+1, " + std::to_string(n) +
                          ", 2) integer array (timestep, agent, " +
                          (p.coords == Coords::kRowCol ? "(row, col)" : "(x, y)") + ")");
  const auto v = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  auto r = v.unchecked<3>();
  std::vector<std::vector<Cell>> out(static_cast<size_t>(r.shape(0)));
  for (py::ssize_t t = 0; t < r.shape(0); ++t)
    for (py::ssize_t i = 0; i < n; ++i) out[t].push_back(to_cell(p.coords, r(t, i, 0), r(t, i, 1)));
  return out;
}

// --- Result ---------------------------------------------------------------

struct PyResult {
  lagat::ResultFile file;
  Coords coords = Coords::kRowCol;
  int agents = 0;

  std::string field(const char* key) const {
    const std::string* v = file.find(key);
    return v != nullptr ? *v : std::string();
  }
  py::object int_field(const char* key) const {
    const std::string v = field(key);
    if (v.empty() || !solved()) return py::none();
    return py::int_(std::stoll(v));
  }
  py::object float_field(const char* key) const {
    const std::string v = field(key);
    if (v.empty()) return py::none();
    return py::float_(std::stod(v));
  }
  bool solved() const { return field("solved") == "1"; }

  py::array_t<long long> paths() const {
    const auto& s = file.solution;
    py::array_t<long long> out(
        {static_cast<py::ssize_t>(s.size()), static_cast<py::ssize_t>(agents), py::ssize_t{2}});
    auto m = out.mutable_unchecked<3>();
    for (size_t t = 0; t < s.size(); ++t)
      for (size_t i = 0; i < s[t].size(); ++i)
        std::tie(m(t, i, 0), m(t, i, 1)) = pair_of(coords, s[t][i]);
    return out;
  }
};

// --- solve ----------------------------------------------------------------

// One policy per model file for the life of the process (weights read once).
std::shared_ptr<const lagat::Policy> cached_policy(const std::string& path) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const lagat::Policy>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  auto policy = lagat::load_policy(path, "eigen", lagat::PolicyOptions{});
  cache.emplace(path, policy);
  return policy;
}

// Runs the solver on a thread of its own, the GIL released; every 20 ms this thread
// takes the GIL to run Python's signal handlers: KeyboardInterrupt cancels the run
// (it stops within a search iteration) and is raised once the solver returned.
lagat::SolveRun run_interruptibly(const lagat::Instance& ins, const lagat::SolveOptions& o,
                                  const lagat::ActionModel* model, int seed, double limit_ms) {
  std::atomic<bool> cancel{false};
  lagat::SolveRun run;
  std::exception_ptr error;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::promise<void> done;
    std::future<void> finished = done.get_future();
    std::thread worker([&] {
      try {
        run = lagat::run_solver(ins, o, model, seed, limit_ms, nullptr, &cancel);
      } catch (...) {
        error = std::current_exception();
      }
      done.set_value();
    });
    while (finished.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (interrupted) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;  // the exception stays set until we raise it below
        cancel.store(true);
      }
    }
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return run;
}

PyResult solve(const PyInstance& p, double time_limit, const std::string& mode,
               const std::string& model, int seed, py::object threads,
               const std::string& models_dir) {
  if (!(time_limit > 0)) throw py::value_error("time_limit must be positive (seconds)");
  lagat::SolveOptions o;
  o.kind = lagat::parse_solver_kind(mode);
  if (!threads.is_none()) {
    const int t = threads.cast<int>();
    if (t < 1) throw py::value_error("threads must be at least 1 (None: every core)");
    o.search.threads = t;
  }
  std::unique_ptr<lagat::ActionModel> action_model;
  lagat::ModelChoice choice;
  if (o.needs_model()) {
    choice = lagat::resolve_model(model, models_dir, p.ins.grid.get(), "lagat");
    action_model =
        std::make_unique<lagat::PolicyActionModel<lagat::Policy>>(cached_policy(choice.path));
  }
  lagat::SolveRun run = run_interruptibly(p.ins, o, action_model.get(), seed, time_limit * 1000.0);
  if (!run.problem.empty()) throw std::runtime_error(run.problem);
  if (o.needs_model()) {
    run.result.set("model", choice.path);
    run.result.set("model_choice", choice.choice());
  }
  PyResult r;
  r.file = std::move(run.result);
  r.coords = p.coords;
  r.agents = p.ins.num_agents();
  return r;
}

// --- check, render ----------------------------------------------------------

struct PyCheck {
  lagat::ResultCheck check;
};

lagat::ResultFile as_result_file(const PyInstance& p, const py::handle& paths) {
  lagat::ResultFile f;
  f.fields = {{"solved", "1"}};
  f.starts = lagat::cells_of(*p.ins.grid, p.ins.starts);
  f.goals = lagat::cells_of(*p.ins.grid, p.ins.goals);
  f.solution = read_paths(p, paths);
  return f;
}

PyCheck check(const PyInstance& p, const py::handle& paths) {
  return PyCheck{lagat::check_result(p.ins, as_result_file(p, paths))};
}

void render_svg(const PyInstance& p, const py::handle& paths, const fs::path& out,
                double step_seconds, const std::string& title) {
  const lagat::ResultFile f = as_result_file(p, paths);
  const lagat::ResultCheck c = lagat::check_result(p.ins, f);
  if (!c.valid) throw py::value_error("render_svg: not a valid solution: " + c.problem);
  if (!(step_seconds > 0)) throw py::value_error("step_seconds must be positive");
  lagat::SvgOptions o;
  o.seconds_per_step = step_seconds;
  o.title = title.empty() ? lagat::solution_title(p.ins, c) : title;
  write_text(out, lagat::render_checked_solution(p.ins, c, f.solution, o));
}

}  // namespace

PYBIND11_MODULE(_lagat, m) {
  m.doc() = "lagat's native core (see the lagat package for the documented API)";
  m.attr("__version__") = LAGAT_VERSION;

  // The library's errors name the file, line and problem, as the CLIs print them.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const lagat::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fs::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  // Log to stderr, warnings only unless set_log_level says otherwise.
  if (!spdlog::get("lagat")) spdlog::set_default_logger(spdlog::stderr_color_mt("lagat"));
  spdlog::set_pattern("[lagat] [%l] %v");
  spdlog::set_level(spdlog::level::warn);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        const auto l = spdlog::level::from_str(level);
        if (l == spdlog::level::off && level != "off")
          throw py::value_error("log level must be debug, info, warn, error or off, not '" + level +
                                "'");
        spdlog::set_level(l);
      },
      py::arg("level"));

  py::class_<Grid, std::shared_ptr<Grid>>(
      m, "Grid",
      "A 4-connected grid map.\n\n"
      "Grid(obstacles, name='array'): a 2-D array, rows x columns, True (or 1) = obstacle,\n"
      "POGEMA's obstacle-grid convention (POGEMA's float 0/1 grids are accepted).\n"
      "Grid.from_file(path): a MovingAI .map or a POGEMA text map.\n"
      "Grid.builtin(name): a built-in layout (Grid.builtins() lists them), e.g. the\n"
      "paper's dense-warehouse.")
      .def(py::init([](const py::array& a, const std::string& name) {
             return grid_from_array(a, name);
           }),
           py::arg("obstacles"), py::arg("name") = "array")
      .def_static(
          "from_file",
          [](const fs::path& path) {
            check_file(path);
            return std::make_shared<Grid>(lagat::load_grid(path.string()));
          },
          py::arg("path"))
      .def_static(
          "builtin",
          [](const std::string& name) {
            auto g = lagat::gen::builtin_layout(name);
            if (!g)
              throw py::value_error("no built-in layout '" + name + "' (built-ins: " +
                                    py::str(py::cast(builtin_names())).cast<std::string>() + ")");
            return std::make_shared<Grid>(std::move(*g));
          },
          py::arg("name"))
      .def_static("builtins", &builtin_names)
      .def_property_readonly("width", &Grid::width)
      .def_property_readonly("height", &Grid::height)
      .def_property_readonly("shape",
                             [](const Grid& g) { return py::make_tuple(g.height(), g.width()); })
      .def_property_readonly("name", &Grid::name)
      .def_property_readonly("num_free", &Grid::num_vertices)
      .def_property_readonly("obstacles", &obstacles_of)
      .def_property_readonly("fingerprint", [](const Grid& g) { return lagat::map_fingerprint(g); })
      .def(
          "write_map",
          [](const Grid& g, const fs::path& path) { write_text(path, lagat::to_movingai_map(g)); },
          py::arg("path"))
      .def("__repr__", [](const Grid& g) {
        return "<lagat.Grid '" + g.name() + "' " + std::to_string(g.height()) + " x " +
               std::to_string(g.width()) + ", " + std::to_string(g.num_vertices()) + " free>";
      });

  py::class_<PyInstance>(
      m, "Instance",
      "A MAPF instance: distinct starts and distinct goals on a grid.\n\n"
      "Instance(grid, starts, goals, coords='rc'): (N, 2) integer arrays of (row, col)\n"
      "pairs, or of (x, y) pairs (x = column, y = row) with coords='xy'; paths and\n"
      "positions read and print in the same convention. Cells off the grid, obstacles,\n"
      "duplicates and unreachable goals raise ValueError naming the agent.\n"
      "Instance.from_scen(grid, path, n=0): the first n agents (0: all) of a MovingAI .scen.\n"
      "Instance.random(grid, n, seed=0): n agents drawn as gen_instances draws them.")
      .def(py::init(&make_instance), py::arg("grid"), py::arg("starts"), py::arg("goals"),
           py::arg("coords") = "rc")
      .def_static(
          "from_scen",
          [](std::shared_ptr<Grid> grid, const fs::path& path, int n, const std::string& coords) {
            PyInstance p;
            p.coords = parse_coords(coords);
            if (n < 0) throw py::value_error("n must be >= 0 (0: every agent of the file)");
            check_file(path);
            p.ins = lagat::load_instance(grid, path.string(), n);
            return p;
          },
          py::arg("grid"), py::arg("path"), py::arg("n") = 0, py::arg("coords") = "rc")
      .def_static(
          "random",
          [](std::shared_ptr<Grid> grid, int n, uint64_t seed, const std::string& placement,
             const std::string& coords) {
            PyInstance p;
            p.coords = parse_coords(coords);
            if (n < 1) throw py::value_error("n must be at least 1");
            lagat::gen::Rng rng(seed);
            p.ins = lagat::gen::place_agents(grid, n, lagat::gen::parse_placement(placement), rng);
            return p;
          },
          py::arg("grid"), py::arg("n"), py::arg("seed") = 0, py::arg("placement") = "distinct",
          py::arg("coords") = "rc")
      .def_property_readonly("grid", &grid_of)
      .def_property_readonly("num_agents", [](const PyInstance& p) { return p.ins.num_agents(); })
      .def_property_readonly("coords", [](const PyInstance& p) { return coords_name(p.coords); })
      .def_property_readonly("starts",
                             [](const PyInstance& p) {
                               return pairs_of(p.coords,
                                               lagat::cells_of(*p.ins.grid, p.ins.starts));
                             })
      .def_property_readonly("goals",
                             [](const PyInstance& p) {
                               return pairs_of(p.coords, lagat::cells_of(*p.ins.grid, p.ins.goals));
                             })
      .def(
          "write_scen",
          [](const PyInstance& p, const fs::path& path, const std::string& map_name) {
            write_text(path, lagat::to_movingai_scen(
                                 p.ins, map_name.empty() ? p.ins.grid->name() : map_name));
          },
          py::arg("path"), py::arg("map_name") = "")
      .def("__repr__", [](const PyInstance& p) {
        return "<lagat.Instance " + std::to_string(p.ins.num_agents()) + " agents on '" +
               p.ins.grid->name() + "', coords='" + coords_name(p.coords) + "'>";
      });

  py::class_<PyResult>(
      m, "Result",
      "What lagat.solve returns: `paths` (int array [T+1, N, 2] in the instance's coords;\n"
      "empty when unsolved), soc, soc_lb, makespan, first_solution_ms, model and\n"
      "model_choice (lagat, cspibt), `fields` (every result.txt field) and write(path)\n"
      "(lacam3's result.txt, as solve -o writes it).")
      .def_property_readonly("solved", &PyResult::solved)
      .def_property_readonly("paths", &PyResult::paths)
      .def_property_readonly("soc", [](const PyResult& r) { return r.int_field("soc"); })
      .def_property_readonly("soc_lb", [](const PyResult& r) { return r.int_field("soc_lb"); })
      .def_property_readonly("makespan", [](const PyResult& r) { return r.int_field("makespan"); })
      .def_property_readonly("makespan_lb",
                             [](const PyResult& r) { return r.int_field("makespan_lb"); })
      .def_property_readonly("sum_of_loss",
                             [](const PyResult& r) { return r.int_field("sum_of_loss"); })
      .def_property_readonly("first_solution_ms",
                             [](const PyResult& r) {
                               return r.solved() ? r.float_field("comp_time_initial_solution")
                                                 : py::none();
                             })
      .def_property_readonly("elapsed_ms",
                             [](const PyResult& r) { return r.float_field("comp_time"); })
      .def_property_readonly("solver", [](const PyResult& r) { return r.field("solver"); })
      .def_property_readonly("model",
                             [](const PyResult& r) -> py::object {
                               const std::string* v = r.file.find("model");
                               return v ? py::cast(*v) : py::none();
                             })
      .def_property_readonly("model_choice",
                             [](const PyResult& r) -> py::object {
                               const std::string* v = r.file.find("model_choice");
                               return v ? py::cast(*v) : py::none();
                             })
      .def_property_readonly("coords", [](const PyResult& r) { return coords_name(r.coords); })
      .def_property_readonly("fields",
                             [](const PyResult& r) {
                               py::dict d;
                               for (const auto& [k, v] : r.file.fields) d[py::str(k)] = v;
                               return d;
                             })
      .def(
          "write",
          [](const PyResult& r, const fs::path& path) {
            write_text(path, lagat::format_result(r.file));  // as write_result writes it
          },
          py::arg("path"))
      .def("__repr__", [](const PyResult& r) {
        if (!r.solved()) return "<lagat.Result " + r.field("solver") + ": unsolved>";
        return "<lagat.Result " + r.field("solver") + ": soc " + r.field("soc") + " (lb " +
               r.field("soc_lb") + "), makespan " + r.field("makespan") + ">";
      });

  py::class_<PyCheck>(
      m, "CheckResult",
      "lagat.check's verdict: truthy iff valid; `problem` names the first violation;\n"
      "soc, soc_lb, makespan, makespan_lb and sum_of_loss recomputed from the paths.")
      .def_property_readonly("valid", [](const PyCheck& c) { return c.check.valid; })
      .def_property_readonly("problem", [](const PyCheck& c) { return c.check.problem; })
      .def_property_readonly("soc", [](const PyCheck& c) { return c.check.metrics.soc; })
      .def_property_readonly("soc_lb", [](const PyCheck& c) { return c.check.metrics.soc_lb; })
      .def_property_readonly("makespan", [](const PyCheck& c) { return c.check.metrics.makespan; })
      .def_property_readonly("makespan_lb",
                             [](const PyCheck& c) { return c.check.metrics.makespan_lb; })
      .def_property_readonly("sum_of_loss",
                             [](const PyCheck& c) { return c.check.metrics.sum_of_loss; })
      .def("__bool__", [](const PyCheck& c) { return c.check.valid; })
      .def("__repr__", [](const PyCheck& c) {
        if (!c.check.valid) return "<lagat.CheckResult invalid: " + c.check.problem + ">";
        return "<lagat.CheckResult valid: soc " + std::to_string(c.check.metrics.soc) + " (lb " +
               std::to_string(c.check.metrics.soc_lb) + ")>";
      });

  m.def("solve", &solve, py::arg("instance"), py::arg("time_limit"), py::arg("mode"),
        py::arg("model"), py::arg("seed"), py::arg("threads"), py::arg("models_dir"));
  m.def("check", &check, py::arg("instance"), py::arg("paths"));
  m.def("render_svg", &render_svg, py::arg("instance"), py::arg("paths"), py::arg("path"),
        py::arg("step_seconds"), py::arg("title"));
  m.def("default_models_dir_candidates", &lagat::default_models_dir_candidates);
}
