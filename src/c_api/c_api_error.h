#pragma once
// The error channel of the C interface (controller_c.h, plant_c.h): a thread-local message
// buffer (no allocation) and Guard(), which turns every exception into a status code.

#include <exception>
#include <new>
#include <stdexcept>

#include "suspsim/controller_c.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim::c_api {

/// Stores `message` (truncated to the buffer) as this thread's last error; returns `status`.
suspsim_status Fail(suspsim_status status, const char* message) noexcept;

/// Runs `body` (which returns a suspsim_status) and maps any exception to a status with its
/// message: ScenarioError -> SUSPSIM_ERROR_SCENARIO, std::invalid_argument and other
/// std::logic_error -> SUSPSIM_ERROR_INVALID_ARGUMENT, std::bad_alloc and everything else ->
/// SUSPSIM_ERROR_INTERNAL.
template <class Body>
suspsim_status Guard(Body&& body) noexcept {
  try {
    return body();
  } catch (const ScenarioError& e) {
    return Fail(SUSPSIM_ERROR_SCENARIO, e.what());
  } catch (const std::logic_error& e) {
    return Fail(SUSPSIM_ERROR_INVALID_ARGUMENT, e.what());
  } catch (const std::bad_alloc&) {
    return Fail(SUSPSIM_ERROR_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return Fail(SUSPSIM_ERROR_INTERNAL, e.what());
  } catch (...) {
    return Fail(SUSPSIM_ERROR_INTERNAL, "unknown exception");
  }
}

}  // namespace suspsim::c_api
