// Writes that are whole or nothing: temporaries created exclusively under names nobody can
// predict, a planted link never followed, a killed save's temporary cleaned up by the next save,
// a full disk (a file-size limit in a child process) answered with the one-line error and no
// torn file, and images encoded in memory (the background image saver: ImageSaverTest.cpp). Needs
// no GL.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/io/atomic_file.hpp"
#include "previs/io/image_file.hpp"
#include "noise_image.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;
using namespace previs::test;

namespace {

// A pid that is certainly not running: a child that has exited and been reaped.
pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

// Runs `body` in a child process whose files may not grow past `limit` bytes (RLIMIT_FSIZE, with
// SIGXFSZ ignored, so a write past it fails with EFBIG as on a full disk); the child's exit code.
template <class Body>
int with_file_size_limit(rlim_t limit, Body body) {
    const pid_t child = ::fork();
    if (child == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit small{limit, limit};
        if (::setrlimit(RLIMIT_FSIZE, &small) != 0) ::_exit(100);
        ::_exit(body());
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ImageWriteTest : public TempDirTest {
protected:
    ImageWriteTest() : TempDirTest("previs-write-") {}
};

}  // namespace

TEST_F(ImageWriteTest, TemporariesAreHiddenExclusiveAndUnpredictable) {
    const fs::path target = dir() / "out.png";
    auto a = io::TemporaryFile::create(target, "cannot save");
    auto b = io::TemporaryFile::create(target, "cannot save");
    ASSERT_TRUE(a && b);
    // ".out.tmpPID-" then 16 hex digits then ".png".
    const std::string name = a->path().filename().string(), head = ".out.tmp" + std::to_string(::getpid()) + "-";
    ASSERT_EQ(name.size(), head.size() + 16 + 4) << name;
    EXPECT_EQ(name.substr(0, head.size()), head);
    EXPECT_EQ(name.substr(head.size(), 16).find_first_not_of("0123456789abcdef"), std::string::npos) << name;
    EXPECT_EQ(name.substr(head.size() + 16), ".png");
    EXPECT_NE(a->path(), b->path());
    EXPECT_EQ(a->path().parent_path(), dir());
    EXPECT_EQ(list_dir(dir()).size(), 2u);
}

TEST_F(ImageWriteTest, AnAbandonedTemporaryIsRemoved) {
    {
        auto temporary = io::TemporaryFile::create(dir() / "notes.txt", "cannot save");
        ASSERT_TRUE(temporary);
        ASSERT_TRUE(temporary->write("half"));
    }
    EXPECT_TRUE(list_dir(dir()).empty());
}

TEST_F(ImageWriteTest, ALinkPlantedAtADeadSavesTemporaryIsRemovedNotFollowed) {
    const fs::path victim = dir() / "victim.txt";
    write_text(victim, "precious");
    const std::string planted = ".out.tmp" + std::to_string(dead_pid()) + "-0123456789abcdef.png";
    fs::create_symlink(victim, dir() / planted);
    ASSERT_TRUE(io::save_image(dir() / "out.png", noise(4, 4)));
    EXPECT_EQ(read_text(victim), "precious");
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"out.png", "victim.txt"}));
}

TEST_F(ImageWriteTest, ALiveProcesssTemporaryAndOtherFilesAreLeftAlone) {
    // The parent (the test runner's shell or ctest) is alive: its save may be in flight.
    const std::vector<std::string> others = {".out.tmp" + std::to_string(::getppid()) + "-ab.png",
                                             ".out.tmp" + std::to_string(dead_pid()) + "-ab.jpg",
                                             ".other.tmp" + std::to_string(dead_pid()) + "-ab.png", ".out.tmpx-ab.png",
                                             "out.tmp1-ab.png"};
    for (const std::string& name : others) write_text(dir() / name, "x");
    ASSERT_TRUE(io::save_image(dir() / "out.png", noise(4, 4)));
    std::vector<std::string> expected = others;
    expected.push_back("out.png");
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(list_dir(dir()), expected);
}

TEST_F(ImageWriteTest, TheNextSaveCleansUpAfterASaveKilledBeforeItsRename) {
    const fs::path target = dir() / "cues.json";
    ASSERT_TRUE(io::write_file_atomic(target, "old"));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        (void)io::write_file_atomic(target, "new", [](const fs::path&) -> Result<void> {
            ::raise(SIGKILL);
            return {};
        });
        ::_exit(1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_EQ(list_dir(dir()).size(), 2u);  // the killed save's temporary stayed
    ASSERT_TRUE(io::write_file_atomic(target, "newer"));
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
    EXPECT_EQ(read_text(target), "newer");
}

TEST_F(ImageWriteTest, AFullDiskIsTheOneLineErrorAndLeavesTheOldImage) {
    const fs::path target = dir() / "still.png";
    ASSERT_TRUE(io::save_image(target, noise(2, 2)));
    const std::string old = read_text(target);
    const std::string expected = target.string() + ": cannot save: write: " + std::strerror(EFBIG);
    // Encoded here: the child only writes (a forked child should not start libraries' threads).
    auto bytes = io::encode_image(target, noise(256, 256));  // about 190 KiB
    ASSERT_TRUE(bytes);
    const int code = with_file_size_limit(4096, [&] {
        auto saved = io::write_file_atomic(target, std::string_view(reinterpret_cast<const char*>(bytes->data()),
                                                                    bytes->size()));
        if (saved) return 2;
        return saved.error().message == expected ? 0 : 3;
    });
    EXPECT_EQ(code, 0) << "2: the save succeeded; 3: another message than " << expected;
    EXPECT_EQ(read_text(target), old);
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"still.png"});
}

TEST_F(ImageWriteTest, EveryFormatIsEncodedInMemoryAndWrittenWhole) {
    const DisplayImage display = noise(16, 8);
    const Image linear = to_image(display);
    for (const char* name : {"a.jpg", "a.exr", "a.png", "b.png"}) {
        const fs::path file = dir() / name;
        const bool from_bytes = name[0] == 'b';  // the 8-bit path, with no float pass
        auto bytes = from_bytes ? io::encode_image(file, display) : io::encode_image(file, linear);
        ASSERT_TRUE(bytes) << bytes.error().message;
        ASSERT_TRUE(from_bytes ? io::save_image(file, display) : io::save_image(file, linear));
        EXPECT_EQ(read_text(file), std::string(bytes->begin(), bytes->end())) << name;
        auto in = OIIO::ImageInput::open(file.string());
        ASSERT_TRUE(in) << name;
        EXPECT_EQ(in->spec().width, 16);
        EXPECT_EQ(in->spec().height, 8);
    }
    // The 8-bit path stores exactly the bytes given, as the float path does their values.
    EXPECT_EQ(read_text(dir() / "a.png"), read_text(dir() / "b.png"));
    auto in = OIIO::ImageInput::open((dir() / "b.png").string());
    std::vector<std::uint8_t> back(display.pixels.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
    EXPECT_EQ(back, display.pixels);
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"a.exr", "a.jpg", "a.png", "b.png"}));  // no temporaries
    auto exr = io::encode_image(dir() / "c.exr", display);
    ASSERT_FALSE(exr);
    EXPECT_EQ(exr.error().message, (dir() / "c.exr").string() + ": an EXR holds linear values, not a display image's");
}
