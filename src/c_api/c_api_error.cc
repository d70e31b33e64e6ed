#include "c_api_error.h"

#include <cstring>

namespace suspsim::c_api {
namespace {

constexpr std::size_t kMessageCapacity = 1024;
thread_local char g_last_error[kMessageCapacity] = "";

}  // namespace

suspsim_status Fail(suspsim_status status, const char* message) noexcept {
  if (message == nullptr) message = "";
  std::strncpy(g_last_error, message, kMessageCapacity - 1);
  g_last_error[kMessageCapacity - 1] = '\0';
  return status;
}

}  // namespace suspsim::c_api

extern "C" const char* suspsim_last_error(void) { return suspsim::c_api::g_last_error; }

extern "C" const char* suspsim_status_name(suspsim_status status) {
  switch (status) {
    case SUSPSIM_OK: return "ok";
    case SUSPSIM_ERROR_NULL_ARGUMENT: return "null_argument";
    case SUSPSIM_ERROR_INVALID_ARGUMENT: return "invalid_argument";
    case SUSPSIM_ERROR_SCENARIO: return "scenario";
    case SUSPSIM_ERROR_NON_FINITE: return "non_finite";
    case SUSPSIM_ERROR_UNSUPPORTED: return "unsupported";
    case SUSPSIM_ERROR_INTERNAL: return "internal";
  }
  return "unknown";
}
