// hrlnav._core: the simulator, agents and evaluation for Python. Bad input raises
// ValueError with the C++ message (file and field), as the command line prints it.
#include <pybind11/pybind11.h>

#include <exception>

#include "bindings.hpp"
#include "hrlnav/baselines/learned_crowd.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/install_paths.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "hrlnav's C++ core; use the hrlnav package, which wraps it gymnasium-style.";
  hrlnav::register_learned_crowd();  // crowd="learned:POLICY.pt"
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hrlnav::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def(
      "installed_data_dir", [] { return hrlnav::installed_data_dir().string(); },
      "PREFIX/share/hrlnav when this package was installed there (its worlds, models, configs); '' in a build tree.");
  hrlnav::python::bind_env(m);
  hrlnav::python::bind_vec_env(m);
  hrlnav::python::bind_agents(m);
  hrlnav::python::bind_evaluation(m);
}
