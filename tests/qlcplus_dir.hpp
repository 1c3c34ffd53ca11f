// PREVIS_QLCPLUS_DIR pointed at a folder for one test's lifetime, so that what QLC+'s library the
// reader and the fixture library see is the test's own, never qlcplus-data's.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace previs::test {

class QlcplusDir {
public:
    explicit QlcplusDir(const std::filesystem::path& dir) {
        if (const char* was = std::getenv("PREVIS_QLCPLUS_DIR")) previous_ = was;
        ::setenv("PREVIS_QLCPLUS_DIR", dir.c_str(), 1);
    }
    ~QlcplusDir() {
        if (previous_) ::setenv("PREVIS_QLCPLUS_DIR", previous_->c_str(), 1);
        else ::unsetenv("PREVIS_QLCPLUS_DIR");
    }
    QlcplusDir(const QlcplusDir&) = delete;
    QlcplusDir& operator=(const QlcplusDir&) = delete;

private:
    std::optional<std::string> previous_;
};

}  // namespace previs::test
