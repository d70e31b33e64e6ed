#pragma once
// The browser code embedded into report.html (generated from web/ at build time:
// cmake/SuspsimHtmlAssets.cmake).

namespace suspsim::detail {

extern const bool kHtmlAssetsPresent;  ///< false: the build found no web/node_modules
extern const char* const kUplotVersion;
extern const char* const kUplotJs;
extern const char* const kUplotCss;
extern const char* const kReportJs;
extern const char* const kReportCss;

}  // namespace suspsim::detail
