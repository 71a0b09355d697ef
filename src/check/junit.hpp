#pragma once
// JUnit XML of a check, the format GitLab, GitHub Actions reporters and Jenkins read: one
// testsuite per scenario, one testcase per item; a failure carries the figures and the
// paths of the actual, expected and diff images (GitLab shows [[ATTACHMENT|...]] images).
#include <string>

#include "check/check_run.hpp"

namespace stickslip::check {

/// The XML text. No timings: the same results give the same bytes.
std::string junit_xml(const CheckSpec& spec, const CheckSummary& summary);

}  // namespace stickslip::check
