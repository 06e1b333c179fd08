#pragma once
// Debug assertions of physical invariants, in the manner of deal.II's Assert: active in Debug
// builds (NDEBUG not defined), compiled away in Release builds, so that hot loops pay nothing.
//   AERO_ASSERT(rho > 0.0, "density " << rho << " at node " << p);
// A violated invariant is a defect of the tool, not a user error (user errors are checked with
// clear messages elsewhere, whatever the build): the assertion prints the condition, file, line
// and message on stderr and aborts (safe inside OpenMP regions, leaves a core for the debugger).
#ifdef NDEBUG
#define AERO_ASSERT(cond, message) ((void)0)
#else
#include <cstdio>
#include <cstdlib>
#include <sstream>
#define AERO_ASSERT(cond, message)                                                                          \
  do {                                                                                                      \
    if (!(cond)) {                                                                                          \
      std::ostringstream aero_assert_text_;                                                                 \
      aero_assert_text_ << message;                                                                         \
      std::fprintf(stderr, "assertion '%s' failed at %s:%d: %s (a defect of the tool: please report it)\n", \
                   #cond, __FILE__, __LINE__, aero_assert_text_.str().c_str());                             \
      std::abort();                                                                                         \
    }                                                                                                       \
  } while (false)
#endif
