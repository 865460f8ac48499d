// imbbop._imbbop: the C++ library as a Python module (python/imbbop wraps it). C++ errors
// become Python exceptions with the same one-line messages: agent::StrategyError is
// imbbop.StrategyError (a ValueError), std::invalid_argument ValueError, std::out_of_range
// IndexError, other std::exceptions RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "imbbop/agent/strategy.h"

namespace py = pybind11;

PYBIND11_MODULE(_imbbop, m) {
  m.doc() = "imbbop: ideal teammate and opponent models for simulated robot soccer (C++ core)";
  m.attr("__version__") = IMBBOP_VERSION;
  static py::exception<imbbop::agent::StrategyError> strategy_error(m, "StrategyError",
                                                                    PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const imbbop::agent::StrategyError& e) {
      strategy_error(e.what());
    }
  });
  imbbop::python::BindSim(m);
  imbbop::python::BindModel(m);
  imbbop::python::BindExperiment(m);
  imbbop::python::BindEnv(m);
}
