// index.html in headless Chromium, opened from disk and from a static server: no console
// errors, every image loads, every video reaches a playable state (readyState >= 3; Debian's
// chromium plays H.264). The page's ?selftest script writes the outcome into the DOM, read
// back with --dump-dom. A screenshot goes to <build>/report-test/index-screenshot.png.
#include <poll.h>
#include <signal.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "report_test_util.hpp"

namespace stickslip::report {
namespace {

namespace fs = std::filesystem;

const char* kChromium = "/usr/bin/chromium";

std::string chromium_flags(const fs::path& profile) {
    return std::string(kChromium) +
           " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
           " --disable-component-update --disable-sync --autoplay-policy=no-user-gesture-required --user-data-dir=" +
           profile.string();
}

/// Runs a shell command, stdout into `out`, stderr into `err`; returns its exit code.
int shell(const std::string& cmd, const fs::path& out, const fs::path& err) {
    const std::string full = cmd + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int rc = std::system(full.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

fs::path report_dir() { return test::shared_small_report(); }

/// Opens url with ?selftest and returns the result line, checking the console stayed silent.
std::string selftest(const std::string& url, const std::string& tag) {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "report-test" / "html";
    fs::create_directories(dir);
    const fs::path profile = dir / ("profile-" + tag);
    fs::remove_all(profile);
    const fs::path dom = dir / ("dom-" + tag + ".html"), log = dir / ("chromium-" + tag + ".log");
    const int rc = shell("timeout 60 " + chromium_flags(profile) +
                             " --enable-logging=stderr --v=0 --virtual-time-budget=30000 --dump-dom '" + url + "?selftest'",
                         dom, log);
    EXPECT_EQ(rc, 0) << test::read_text(log);
    const std::string html = test::read_text(dom);
    const std::string chromium_log = test::read_text(log);
    // Console messages are logged as "CONSOLE(line)"; the page writes none when all is well.
    EXPECT_EQ(chromium_log.find("CONSOLE"), std::string::npos) << chromium_log;
    const std::regex result(R"(SELFTEST (PASS|FAIL)[^<]*)");
    std::smatch m;
    if (!std::regex_search(html, m, result)) {
        ADD_FAILURE() << "no self-test result in the DOM: " << html.substr(0, 2000);
        return "";
    }
    return m[0];
}

TEST(ReportHtml, WorksFromDisk) {
    REQUIRE_CLI();
    if (!fs::exists(kChromium)) GTEST_SKIP() << "no " << kChromium;
    const fs::path out = report_dir();
    const std::string r = selftest("file://" + (out / "index.html").string(), "file");
    EXPECT_EQ(r.rfind("SELFTEST PASS images=8/8 videos=5/5 tracks=1/1", 0), 0u) << r;
    // A screenshot for people to look at.
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "report-test" / "html";
    const fs::path shot = fs::path(STICKSLIP_BINARY_DIR) / "report-test" / "index-screenshot.png";
    fs::remove(shot);
    fs::remove_all(dir / "profile-shot");
    shell(chromium_flags(dir / "profile-shot") + " --window-size=1280,2400 --hide-scrollbars --virtual-time-budget=10000 --screenshot=" +
              shot.string() + " 'file://" + (out / "index.html").string() + "'",
          dir / "shot.out", dir / "shot.err");
    EXPECT_TRUE(fs::exists(shot)) << test::read_text(dir / "shot.err");
    std::printf("[screenshot] %s\n", shot.c_str());
}

TEST(ReportHtml, WorksFromAStaticServer) {
    REQUIRE_CLI();
    if (!fs::exists(kChromium)) GTEST_SKIP() << "no " << kChromium;
    if (std::system("command -v python3 >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3 for a static server";
    const fs::path out = report_dir();
    // A static server in the report's parent, on a port the system picks (port 0: no clash
    // with another server): the report is a sub-folder URL. It prints its port once bound.
    int from_server[2];
    ASSERT_EQ(::pipe(from_server), 0);
    const pid_t server = ::fork();
    if (server == 0) {
        ::setpgid(0, 0);
        const std::string d = out.parent_path().string();
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(from_server[1], 1);
        ::dup2(null, 2);
        ::execlp("python3", "python3", "-u", "-m", "http.server", "0", "--bind", "127.0.0.1", "--directory", d.c_str(),
                 static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(from_server[1]);
    std::string said;
    std::smatch port;
    const std::regex serving(R"(Serving HTTP on \S+ port (\d+))");
    pollfd fd{from_server[0], POLLIN, 0};
    char buffer[256];
    while (!std::regex_search(said, port, serving) && ::poll(&fd, 1, 30000) > 0) {
        const ssize_t n = ::read(from_server[0], buffer, sizeof buffer);
        if (n <= 0) break;
        said.append(buffer, static_cast<std::size_t>(n));
    }
    if (!std::regex_search(said, port, serving)) {
        ::kill(server, SIGTERM);
        test::wait_exit(server);
        ::close(from_server[0]);
        FAIL() << "the static server did not say its port within 30 s: '" << said << "'";
    }
    const std::string url = "http://127.0.0.1:" + port[1].str() + "/" + out.filename().string() + "/index.html";
    const std::string r = selftest(url, "http");
    ::kill(server, SIGTERM);
    test::wait_exit(server);
    ::close(from_server[0]);
    EXPECT_EQ(r.rfind("SELFTEST PASS images=8/8 videos=5/5 tracks=1/1", 0), 0u) << r;
}

}  // namespace
}  // namespace stickslip::report
