// The background image saver (previs::io's ImageSaver, a worker thread): saves in order, the first
// failure stopping the rest, everything submitted finished. Its own binary, so that the
// ThreadSanitizer build (label "threaded") builds and runs it without the other io tests.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/io/image_saver.hpp"
#include "noise_image.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;
using namespace previs::test;

namespace {

class ImageSaverTest : public TempDirTest {
protected:
    ImageSaverTest() : TempDirTest("previs-saver-") {}
};

}  // namespace

TEST_F(ImageSaverTest, SaverWritesInOrderAndStopsAtTheFirstFailure) {
    const fs::path missing = dir() / "missing" / "2.png";
    io::ImageSaver saver;
    ASSERT_TRUE(saver.submit(dir() / "1.png", noise(8, 8)));
    // The second fails (no such folder); the third may be queued before the failure is known,
    // but is never written; after the failure nothing more is taken.
    ASSERT_TRUE(saver.submit(missing, noise(8, 8)));
    (void)saver.submit(dir() / "3.png", noise(8, 8));
    auto done = saver.finish();
    ASSERT_FALSE(done);
    EXPECT_EQ(done.error().message, missing.string() + ": cannot save: create temporary: " + std::strerror(ENOENT));
    auto later = saver.submit(dir() / "4.png", noise(8, 8));
    ASSERT_FALSE(later);
    EXPECT_EQ(later.error().message, done.error().message);
    EXPECT_EQ(saver.saved(), 1u);
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"1.png"});
}

TEST_F(ImageSaverTest, SaverFinishesEverythingSubmitted) {
    {
        io::ImageSaver saver;
        for (int i = 0; i < 5; ++i) ASSERT_TRUE(saver.submit(dir() / (std::to_string(i) + ".png"), noise(32, 32)));
        ASSERT_TRUE(saver.finish());
        EXPECT_EQ(saver.saved(), 5u);
        ASSERT_TRUE(saver.submit(dir() / "5.png", noise(32, 32)));
    }  // the destructor finishes the last one
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"0.png", "1.png", "2.png", "3.png", "4.png", "5.png"}));
}
