// io/ImageFile: still images by extension (PNG, JPEG, TIFF) and animated GIFs, read back with OpenImageIO;
// atomic writes (nothing at the path, no temporary beside it, when a write fails or is cancelled).

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Error.h"
#include "io/ImageFile.h"
#include "support/TestData.h"

using namespace kinema;
namespace fs = std::filesystem;

namespace {

/// A test picture: every pixel different, `channels` bytes each, rows `pad` bytes longer than needed.
struct Picture {
    int width, height, channels, pad;
    std::vector<std::uint8_t> bytes;
    Picture(int w, int h, int c, int p = 0) : width(w), height(h), channels(c), pad(p) {
        bytes.assign(static_cast<std::size_t>((w * c + p) * h), 0xEE);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int k = 0; k < c; ++k)
                    at(x, y, k) = static_cast<std::uint8_t>((x * 40 + y * 25 + k * 70) % 256);
    }
    std::uint8_t& at(int x, int y, int k) {
        return bytes[static_cast<std::size_t>(y * (width * channels + pad) + x * channels + k)];
    }
    io::PixelView view() const {
        return {bytes.data(), width, height, channels, static_cast<std::ptrdiff_t>(width * channels + pad)};
    }
};

struct ReadBack {
    std::string format;
    OIIO::ImageSpec spec;
    std::vector<std::uint8_t> pixels;  ///< packed
    int subimages = 0;
};

ReadBack readBack(const fs::path& path) {
    ReadBack r;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // the stored alpha, not premultiplied
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) {
        ADD_FAILURE() << "cannot read " << path << ": " << OIIO::geterror();
        return r;
    }
    r.format = in->format_name();
    r.spec = in->spec();
    r.pixels.resize(r.spec.image_bytes());
    EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::UINT8, r.pixels.data()))
        << in->geterror();
    while (in->seek_subimage(r.subimages, 0)) ++r.subimages;
    return r;
}

/// The names in `dir` (to see that no temporary is left beside a target).
std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

const io::ImageMetadata kMetadata{"Kinema test 1.2.3", "walk.bvh, frame 12 (0.100 s), lines, front view"};

}  // namespace

TEST(ImageFile, PngRoundTripsSizeChannelsPixelsAndMetadata) {
    const fs::path dir = test::scratchDir("ImageFilePng");
    const Picture rgb(7, 5, 3, 3);  // padded rows: the stride is honoured
    io::writeImageFile(dir / "rgb.png", rgb.view(), kMetadata);
    const ReadBack r = readBack(dir / "rgb.png");
    EXPECT_EQ(r.format, "png");
    EXPECT_EQ(r.spec.width, 7);
    EXPECT_EQ(r.spec.height, 5);
    EXPECT_EQ(r.spec.nchannels, 3);
    EXPECT_EQ(r.subimages, 1);
    ASSERT_EQ(r.pixels.size(), 7u * 5u * 3u);
    Picture copy = rgb;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x)
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(r.pixels[static_cast<std::size_t>((y * 7 + x) * 3 + k)], copy.at(x, y, k))
                    << x << "," << y;
    EXPECT_EQ(r.spec.get_string_attribute("Software"), kMetadata.software);
    EXPECT_EQ(r.spec.get_string_attribute("ImageDescription"), kMetadata.description);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"rgb.png"});
}

TEST(ImageFile, PngKeepsAlpha) {
    const fs::path dir = test::scratchDir("ImageFileAlpha");
    Picture rgba(4, 3, 4);
    rgba.at(2, 1, 3) = 0;
    io::writeImageFile(dir / "a.png", rgba.view());
    const ReadBack r = readBack(dir / "a.png");
    ASSERT_EQ(r.spec.nchannels, 4);
    EXPECT_EQ(r.spec.alpha_channel, 3);
    EXPECT_EQ(r.pixels[(1 * 4 + 2) * 4 + 3], 0);
    EXPECT_EQ(r.pixels[(1 * 4 + 2) * 4 + 0], rgba.at(2, 1, 0));
    EXPECT_TRUE(r.spec.get_string_attribute("Software").empty());
}

TEST(ImageFile, JpegAndTiffByExtensionCaseInsensitive) {
    const fs::path dir = test::scratchDir("ImageFileFormats");
    // Smooth content (JPEG is lossy): a gentle gradient.
    Picture smooth(32, 16, 4);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x)
            for (int k = 0; k < 4; ++k)
                smooth.at(x, y, k) = static_cast<std::uint8_t>(60 + x * 3 + y * 2 + k * 10);
    for (const auto& [name, format] :
         {std::pair{"a.JPG", "jpeg"}, std::pair{"b.jpeg", "jpeg"}, std::pair{"c.tif", "tiff"},
          std::pair{"d.TIFF", "tiff"}, std::pair{"e.PNG", "png"}}) {
        io::writeImageFile(dir / name, smooth.view(), kMetadata);
        const ReadBack r = readBack(dir / name);
        EXPECT_EQ(r.format, format) << name;
        EXPECT_EQ(r.spec.width, 32) << name;
        EXPECT_EQ(r.spec.height, 16) << name;
        EXPECT_EQ(r.spec.nchannels, std::string(format) == "jpeg" ? 3 : 4) << name;  // JPEG drops alpha
        EXPECT_EQ(r.spec.get_string_attribute("Software"), kMetadata.software) << name;
        EXPECT_EQ(r.spec.get_string_attribute("ImageDescription"), kMetadata.description) << name;
        const int channels = r.spec.nchannels;
        const int got = r.pixels[static_cast<std::size_t>((8 * 32 + 20) * channels + 1)];
        EXPECT_NEAR(got, smooth.at(20, 8, 1), std::string(format) == "jpeg" ? 4 : 0) << name;
    }
}

TEST(ImageFile, UnknownExtensionListsTheSupportedOnesAndWritesNothing) {
    const fs::path dir = test::scratchDir("ImageFileUnknown");
    const Picture p(2, 2, 3);
    for (const char* name : {"shot.bmp", "shot", "shot.gif"}) {
        try {
            io::writeImageFile(dir / name, p.view());
            ADD_FAILURE() << name << " was accepted";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find((dir / name).string()), std::string::npos) << what;
            EXPECT_NE(what.find(".png, .jpg, .jpeg, .tif, .tiff"), std::string::npos) << what;
        }
    }
    EXPECT_TRUE(entries(dir).empty());
    EXPECT_EQ(io::imageFormatFor("x.Jpeg"), io::ImageFormat::Jpeg);
}

TEST(ImageFile, UnwritablePlaceLeavesNothingAndNamesThePath) {
    const fs::path dir = test::scratchDir("ImageFileUnwritable");
    std::ofstream(dir / "blocker") << "a file, not a folder";
    const Picture p(3, 3, 3);
    for (const fs::path& target : {dir / "blocker" / "out.png", dir / "missing" / "out.png",
                                   fs::path("/proc/kinema-image-test.png")}) {
        try {
            io::writeImageFile(target, p.view(), kMetadata);
            ADD_FAILURE() << target << " was written";
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
        }
        EXPECT_FALSE(fs::exists(target));
    }
    EXPECT_EQ(entries(dir), std::vector<std::string>{"blocker"});
}

TEST(ImageFile, ReplacesAnExistingFileWhole) {
    const fs::path dir = test::scratchDir("ImageFileReplace");
    std::ofstream(dir / "shot.png") << "old";
    const Picture p(5, 4, 3);
    io::writeImageFile(dir / "shot.png", p.view());
    EXPECT_EQ(readBack(dir / "shot.png").spec.width, 5);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"shot.png"});
}

TEST(ImageFile, EmptyPixelsAreRefused) {
    const fs::path dir = test::scratchDir("ImageFileEmpty");
    EXPECT_THROW(io::writeImageFile(dir / "e.png", io::PixelView{}), Error);
    std::vector<std::uint8_t> two(2 * 2 * 2);
    EXPECT_THROW(io::writeImageFile(dir / "e.png", io::PixelView{two.data(), 2, 2, 2, 0}), Error);
    EXPECT_TRUE(entries(dir).empty());
}

TEST(GifWriter, SubimageCountIsTheFramesAddedAtTheRoundedRate) {
    const fs::path dir = test::scratchDir("GifWriterFrames");
    io::GifWriter gif;
    gif.open(dir / "walk.GIF", 40, 30, 15.0, kMetadata);
    EXPECT_DOUBLE_EQ(gif.frameSeconds(), 0.07);  // 100/15 = 6.67 hundredths, rounded
    for (int f = 0; f < 6; ++f) {
        Picture frame(40, 30, f % 2 ? 4 : 3);  // RGB and RGBA frames alike
        for (int y = 0; y < 30; ++y)
            for (int x = 0; x < 40; ++x) frame.at(x, y, 0) = static_cast<std::uint8_t>(x == f * 5 ? 255 : 20);
        gif.addFrame(frame.view());
        EXPECT_FALSE(fs::exists(dir / "walk.GIF")) << "nothing before finish()";
    }
    EXPECT_EQ(gif.frameCount(), 6);
    gif.finish();
    EXPECT_FALSE(gif.isOpen());
    const ReadBack r = readBack(dir / "walk.GIF");
    EXPECT_EQ(r.format, "gif");
    EXPECT_EQ(r.subimages, 6);
    EXPECT_EQ(r.spec.width, 40);
    EXPECT_EQ(r.spec.height, 30);
    EXPECT_NEAR(r.spec.get_float_attribute("FramesPerSecond"), 100.0 / 7.0, 1e-3);
    EXPECT_EQ(r.spec.get_int_attribute("oiio:LoopCount", -1), 0);
    EXPECT_EQ(r.spec.get_string_attribute("ImageDescription"), kMetadata.description);  // a GIF comment
    EXPECT_EQ(entries(dir), std::vector<std::string>{"walk.GIF"});
}

TEST(GifWriter, RateLimitsAndBadInput) {
    const fs::path dir = test::scratchDir("GifWriterBad");
    io::GifWriter gif;
    gif.open(dir / "fast.gif", 4, 4, 100.0);
    EXPECT_DOUBLE_EQ(gif.frameSeconds(), 0.02);  // the fastest browsers play as meant
    const Picture wrong(5, 4, 3);
    try {
        gif.addFrame(wrong.view());
        ADD_FAILURE() << "a frame of another size was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("5x4"), std::string::npos) << e.what();
    }
    EXPECT_THROW(gif.finish(), Error);  // no frame
    EXPECT_THROW(gif.open(dir / "a.png", 4, 4, 10.0), Error);
    EXPECT_THROW(gif.open(dir / "a.gif", 0, 4, 10.0), Error);
    EXPECT_THROW(gif.open(dir / "a.gif", 4, 4, 0.0), Error);
    EXPECT_THROW(gif.addFrame(Picture(4, 4, 3).view()), Error);  // not open
    EXPECT_TRUE(entries(dir).empty());
}

TEST(GifWriter, CancelledOrDestroyedWritesNothing) {
    const fs::path dir = test::scratchDir("GifWriterCancel");
    const Picture frame(8, 8, 3);
    {
        io::GifWriter gif;
        gif.open(dir / "a.gif", 8, 8, 10.0);
        gif.addFrame(frame.view());
        gif.addFrame(frame.view());
    }  // destroyed before finish()
    io::GifWriter gif;
    gif.open(dir / "b.gif", 8, 8, 10.0);
    gif.addFrame(frame.view());
    gif.cancel();
    EXPECT_FALSE(gif.isOpen());
    EXPECT_THROW(gif.finish(), Error);
    EXPECT_TRUE(entries(dir).empty());
}

TEST(GifWriter, UnwritableFolderFailsAtFinishAndLeavesNothing) {
    const fs::path dir = test::scratchDir("GifWriterUnwritable");
    std::ofstream(dir / "blocker") << "x";
    const fs::path target = dir / "blocker" / "walk.gif";
    io::GifWriter gif;
    gif.open(target, 8, 8, 10.0);
    gif.addFrame(Picture(8, 8, 3).view());
    try {
        gif.finish();
        ADD_FAILURE() << "written";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(entries(dir), std::vector<std::string>{"blocker"});
}

TEST(GifWriter, FramesEncodedInParallelRunsAreJoinedInOrder) {
    // More frames than several runs of the encoders: every frame is there, in order, with its own colour.
    const fs::path dir = test::scratchDir("GifWriterRuns");
    io::GifWriter gif;
    gif.open(dir / "runs.gif", 24, 16, 10.0);
    constexpr int kFrames = 29;
    const auto colourOf = [](int f) {
        return std::array<int, 3>{(f * 37) % 256, (f * 91 + 40) % 256, 255 - f * 8};
    };
    for (int f = 0; f < kFrames; ++f) {
        Picture frame(24, 16, 3);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 24; ++x)
                for (int k = 0; k < 3; ++k)
                    frame.at(x, y, k) = static_cast<std::uint8_t>(colourOf(f)[static_cast<std::size_t>(k)]);
        while (!gif.waitForRoom(100)) {
        }
        gif.addFrame(frame.view());
        if (f == 10) {
            EXPECT_TRUE(gif.waitForEncoding(60000));  // hands a part-filled run over; more frames follow
        }
    }
    EXPECT_TRUE(gif.waitForEncoding(60000));
    EXPECT_EQ(gif.encodedFrames(), kFrames);
    gif.finish();
    auto in = OIIO::ImageInput::open((dir / "runs.gif").string());
    ASSERT_TRUE(in) << OIIO::geterror();
    int frames = 0;
    std::vector<std::uint8_t> rgb(24 * 16 * 4);
    while (in->seek_subimage(frames, 0)) {
        ASSERT_TRUE(in->read_image(frames, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data())) << in->geterror();
        const auto want = colourOf(frames);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rgb[static_cast<std::size_t>(5 * 24 * 3 + 7 * 3 + k)],
                        want[static_cast<std::size_t>(k)], 12)
                << "frame " << frames;
        ++frames;
    }
    EXPECT_EQ(frames, kFrames);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"runs.gif"});
}
