#pragma once
// Shared helpers of the db tests: a scratch folder per test and file byte access.

#include "library.h"
#include "sqlite_db.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <unistd.h>

namespace hc::db::test {

/// A fresh folder under the system temp folder, removed at the end of the test.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path = std::filesystem::temp_directory_path() /
                 ("handcode-db-" + std::to_string(::getpid()) + "-" + info->test_suite_name() +
                  "-" + info->name());
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() { std::filesystem::remove_all(m_path); }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

inline std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

/// Opens a library, failing the test (and returning null) when it cannot be opened.
inline std::unique_ptr<Library> openOrFail(const std::string& path, bool seed = true) {
    OpenOptions options;
    options.seed = seed;
    auto library = Library::open(path, options);
    EXPECT_TRUE(library.ok()) << (library.ok() ? "" : library.error().describe());
    return library.ok() ? std::move(library.value()) : nullptr;
}

/// A raw connection for arranging a file state the Library API would not produce.
inline std::unique_ptr<Connection> rawConnection(const std::string& path) {
    auto db = Connection::open(path, Connection::Mode::Create);
    EXPECT_TRUE(db.ok());
    return db.ok() ? std::move(db.value()) : nullptr;
}

/// Library export text from the entry lines given (header added).
inline std::string libraryText(const std::string& lines) {
    return "# handcode-library 1 profile=paper\n" + lines;
}

} // namespace hc::db::test
