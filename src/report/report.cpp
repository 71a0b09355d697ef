#include "report/report.hpp"

namespace stickslip::report {

std::filesystem::path default_report_path() { return STICKSLIP_DEFAULT_REPORT; }

}  // namespace stickslip::report
