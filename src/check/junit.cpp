#include "check/junit.hpp"

#include <map>

namespace stickslip::check {
namespace {

/// Text for an XML attribute or element: the five special characters escaped and control
/// characters (not allowed in XML 1.0) dropped.
std::string xml_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (const char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            case '\n': out += "&#10;"; break;
            default:
                if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t') out += ch;
        }
    }
    return out;
}

const char* kind_name(ItemKind k) {
    switch (k) {
        case ItemKind::Metrics: return "metrics";
        case ItemKind::Frame: return "frame";
        case ItemKind::Page: return "page";
    }
    return "item";
}

}  // namespace

std::string junit_xml(const CheckSpec& spec, const CheckSummary& summary) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<const ItemResult*>> suites;
    for (const ItemResult& r : summary.items) {
        if (!suites.count(r.scenario)) order.push_back(r.scenario);
        suites[r.scenario].push_back(&r);
    }
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x += "<testsuites name=\"" + xml_escape("stickslip check " + spec.file.filename().string()) + "\" tests=\"" +
         std::to_string(summary.items.size()) + "\" failures=\"" + std::to_string(summary.failed) + "\">\n";
    for (const std::string& scenario : order) {
        const auto& items = suites[scenario];
        int failures = 0;
        for (const ItemResult* r : items) failures += !r->passed;
        x += "  <testsuite name=\"" + xml_escape(scenario) + "\" tests=\"" + std::to_string(items.size()) +
             "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" skipped=\"0\">\n";
        for (const ItemResult* r : items) {
            x += "    <testcase classname=\"" + xml_escape("check." + scenario) + "\" name=\"" + xml_escape(r->name) + "\"";
            if (r->passed) {
                x += "/>\n";
                continue;
            }
            x += ">\n      <failure type=\"" + std::string(r->missing ? "missing-baseline" : kind_name(r->kind)) +
                 "\" message=\"" + xml_escape(r->figures) + "\">" + xml_escape(r->figures);
            for (const std::string& f : r->files) x += xml_escape("\n" + f);
            x += "</failure>\n";
            if (!r->diff_file.empty())
                x += "      <system-out>" + xml_escape("[[ATTACHMENT|" + r->diff_file + "]]") + "</system-out>\n";
            x += "    </testcase>\n";
        }
        x += "  </testsuite>\n";
    }
    x += "</testsuites>\n";
    return x;
}

}  // namespace stickslip::check
