#include "io/ImageFile.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"

namespace kinema::io {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

const char* oiioFormatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png:
            return "png";
        case ImageFormat::Jpeg:
            return "jpeg";
        case ImageFormat::Tiff:
            return "tiff";
    }
    return "png";
}

void checkPixels(const std::filesystem::path& path, const PixelView& pixels) {
    if (!pixels.data || pixels.width <= 0 || pixels.height <= 0)
        throw Error(
            core::format(core::translate("kinema::io::ImageFile", "cannot write %1: the image is empty"),
                         {path.string()}));
    if (pixels.channels != 3 && pixels.channels != 4)
        throw Error(core::format(
            core::translate("kinema::io::ImageFile", "cannot write %1: %2 channels (RGB or RGBA expected)"),
            {path.string(), std::to_string(pixels.channels)}));
    if (pixels.stride() < static_cast<std::ptrdiff_t>(pixels.width) * pixels.channels)
        throw Error(core::format(
            core::translate("kinema::io::ImageFile", "cannot write %1: rows overlap (row stride too small)"),
            {path.string()}));
}

void addMetadata(OIIO::ImageSpec& spec, const ImageMetadata& metadata) {
    if (!metadata.software.empty()) spec.attribute("Software", metadata.software);
    if (!metadata.description.empty()) spec.attribute("ImageDescription", metadata.description);
}

/// The encoder's own words, or a default when it gave none.
std::string oiioError(const OIIO::ImageOutput& out) {
    std::string e = out.geterror();
    if (e.empty()) e = OIIO::geterror();
    return e.empty() ? core::translate("kinema::io::ImageFile", "the encoder failed") : e;
}

/// Writes `bytes` to `path` atomically; an error that does not name the path (one about the temporary beside
/// it) is prefixed with it.
void writeEncoded(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    try {
        writeFileAtomically(path,
                            std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    } catch (const IoError& e) {
        const std::string what = e.what();
        if (what.find(path.string()) != std::string::npos) throw;
        throw IoError(core::format(core::translate("kinema::io::ImageFile", "cannot write %1: %2"),
                                   {path.string(), what}));
    }
}

/// Frames shorter than 2/100 s are shown at 1/10 s by browsers: 50 fps is the fastest that plays as meant.
int delayCentiseconds(double framesPerSecond) {
    return std::max(2, static_cast<int>(std::lround(100.0 / framesPerSecond)));
}

}  // namespace

std::string supportedImageExtensions() {
    return ".png, .jpg, .jpeg, .tif, .tiff";
}

ImageFormat imageFormatFor(const std::filesystem::path& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
    if (ext.empty())
        throw Error(core::format(core::translate("kinema::io::ImageFile", "%1: no extension (images: %2)"),
                                 {path.string(), supportedImageExtensions()}));
    throw Error(
        core::format(core::translate("kinema::io::ImageFile", "%1: unsupported extension %2 (images: %3)"),
                     {path.string(), ext, supportedImageExtensions()}));
}

void writeImageFile(const std::filesystem::path& path, const PixelView& pixels,
                    const ImageMetadata& metadata) {
    const ImageFormat format = imageFormatFor(path);
    checkPixels(path, pixels);
    auto out = OIIO::ImageOutput::create(oiioFormatName(format));
    if (!out)
        throw IoError(
            core::format(core::translate("kinema::io::ImageFile", "cannot write %1: no %2 encoder (%3)"),
                         {path.string(), oiioFormatName(format), OIIO::geterror()}));
    // JPEG has no alpha: an RGBA view is read as RGB with a 4-byte pixel step.
    const int channels = format == ImageFormat::Jpeg ? 3 : pixels.channels;
    OIIO::ImageSpec spec(pixels.width, pixels.height, channels, OIIO::TypeDesc::UINT8);
    addMetadata(spec, metadata);
    // The pixels' alpha is straight (as QImage's RGBA8888 and PNG's): OpenImageIO must not un-premultiply.
    if (channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (format == ImageFormat::Jpeg) spec.attribute("Compression", "jpeg:92");
    // PNG: zlib level 3 and every row filtered as "up" (libpng's default tries all five filters on each row):
    // a 3840x2160 frame of the 3D view in 75 ms instead of 290, and no larger (0.47 MB against 0.48).
    if (format == ImageFormat::Png) {
        constexpr int kPngFilterUp = 0x20;  // PNG_FILTER_UP
        spec.attribute("png:compressionLevel", 3);
        spec.attribute("png:filter", kPngFilterUp);
    }
    if (format == ImageFormat::Tiff) spec.attribute("Compression", "zip");
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    out->set_ioproxy(&memory);
    if (!out->open(path.string(), spec))
        throw IoError(core::format(core::translate("kinema::io::ImageFile", "cannot write %1: %2"),
                                   {path.string(), oiioError(*out)}));
    const bool written =
        out->write_image(OIIO::TypeDesc::UINT8, pixels.data, pixels.channels, pixels.stride());
    const bool closed = out->close();
    if (!written || !closed)
        throw IoError(core::format(core::translate("kinema::io::ImageFile", "cannot write %1: %2"),
                                   {path.string(), oiioError(*out)}));
    writeEncoded(path, bytes);
}

namespace {

/// A run of consecutive frames, encoded as a GIF of its own on a worker thread; the chunks are joined in
/// order.
struct GifChunk {
    std::vector<std::vector<std::uint8_t>> frames;  ///< RGB, rows packed; released once encoded
    std::vector<unsigned char> gif;                 ///< the chunk as a whole GIF stream
    std::string error;                              ///< why it could not be encoded (empty: it was)
    bool encoded = false;                           ///< guarded by the writer's mutex
};

/// Frames per chunk: at most 8, fewer for large frames so that the frames waiting for the encoders (up to two
/// chunks a core) stay near 200 MB. Each chunk's first frame is stored whole (the others only where they
/// differ from the frame before), so shorter chunks make a slightly larger file.
constexpr std::size_t kMaxChunkFrames = 8;
constexpr std::size_t kChunkBytes = 48u << 20;

/// Skips the data sub-blocks at `p` (sizes, then bytes, up to a zero size); false when the stream ends first.
bool skipSubBlocks(const std::vector<unsigned char>& g, std::size_t& p) {
    while (p < g.size()) {
        const std::size_t size = g[p++];
        if (size == 0) return true;
        p += size;
    }
    return false;
}

/// Where the frames of a GIF stream begin (after the header, the screen descriptor, its colour table and the
/// application extensions: the loop count) and where its trailer is. Throws IoError naming `path` for a
/// stream it cannot follow.
std::pair<std::size_t, std::size_t> gifFrameBlocks(const std::vector<unsigned char>& g,
                                                   const std::string& path) {
    const auto broken = [&path] {
        return IoError(core::format(
            core::translate("kinema::io::ImageFile",
                            "cannot write %1: the GIF encoder wrote a stream that cannot be joined"),
            {path}));
    };
    if (g.size() < 14 || std::string_view(reinterpret_cast<const char*>(g.data()), 6) != "GIF89a")
        throw broken();
    std::size_t p = 13;
    if (g[10] & 0x80) p += 3u * (1u << ((g[10] & 7) + 1));  // the global colour table
    std::size_t begin = 0;
    while (p < g.size()) {
        const unsigned char block = g[p];
        if (block == 0x3B) {
            if (begin == 0) throw broken();
            return {begin, p};
        }
        if (block == 0x21 && p + 1 < g.size()) {  // an extension: application (0xFF), or a frame's control
            if (g[p + 1] != 0xFF && begin == 0) begin = p;
            p += 2;
        } else if (block == 0x2C &&
                   p + 10 < g.size()) {  // an image: descriptor, local colour table, LZW data
            if (begin == 0) begin = p;
            const unsigned char flags = g[p + 9];
            p += 10;
            if (flags & 0x80) p += 3u * (1u << ((flags & 7) + 1));
            p += 1;  // the LZW minimum code size
        } else {
            throw broken();
        }
        if (!skipSubBlocks(g, p)) throw broken();
    }
    throw broken();
}

/// A comment extension holding `text` (sub-blocks of at most 255 bytes).
void appendGifComment(std::vector<unsigned char>& gif, const std::string& text) {
    gif.push_back(0x21);
    gif.push_back(0xFE);
    for (std::size_t at = 0; at < text.size(); at += 255) {
        const std::size_t n = std::min<std::size_t>(255, text.size() - at);
        gif.push_back(static_cast<unsigned char>(n));
        gif.insert(gif.end(), text.begin() + static_cast<std::ptrdiff_t>(at),
                   text.begin() + static_cast<std::ptrdiff_t>(at + n));
    }
    gif.push_back(0x00);
}

}  // namespace

struct GifWriter::Impl {
    std::filesystem::path path;
    OIIO::ImageSpec spec;
    int delayCentiseconds = 7;
    int frames = 0;
    std::size_t chunkFrames = kMaxChunkFrames;
    bool isOpen = false;

    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::shared_ptr<GifChunk>> chunks;  ///< in order; the last may still be filling
    std::deque<std::shared_ptr<GifChunk>> queue;    ///< submitted, not taken by a worker yet
    std::size_t submitted = 0;                      ///< chunks handed to the workers
    std::size_t done = 0;                           ///< of them, encoded
    std::vector<std::thread> workers;
    std::atomic<bool> stopping{false};
    std::atomic<int> encoded{0};

    ~Impl() { reset(); }
    std::size_t maxPending() const { return 2 * std::max<std::size_t>(1, workers.size()); }
    bool hasRoom() { return submitted - done < maxPending(); }  // under the mutex
    void work();
    void encode(GifChunk& chunk);
    /// Hands the chunk being filled to the workers.
    void submitLast();
    /// Stops the workers (a chunk being encoded ends after its current frame) and drops everything.
    void reset();
};

void GifWriter::Impl::work() {
    for (;;) {
        std::shared_ptr<GifChunk> chunk;
        {
            std::unique_lock<std::mutex> lock(mutex);
            changed.wait(lock, [this] { return stopping || !queue.empty(); });
            if (stopping) return;
            chunk = queue.front();
            queue.pop_front();
        }
        encode(*chunk);
        {
            const std::lock_guard<std::mutex> lock(mutex);
            chunk->encoded = true;
            ++done;
        }
        changed.notify_all();
    }
}

void GifWriter::Impl::encode(GifChunk& chunk) {
    // Never throws: what goes wrong is the chunk's error, reported by finish().
    try {
        auto out = OIIO::ImageOutput::create("gif");
        if (!out) {
            chunk.error = core::format(core::translate("kinema::io::ImageFile", "no GIF encoder (%1)"),
                                       {OIIO::geterror()});
            return;
        }
        OIIO::Filesystem::IOVecOutput memory(chunk.gif);
        out->set_ioproxy(&memory);
        for (std::size_t i = 0; i < chunk.frames.size() && !stopping; ++i) {
            const bool opened = i == 0 ? out->open(path.string(), spec)
                                       : out->open(path.string(), spec, OIIO::ImageOutput::AppendSubimage);
            if (!opened || !out->write_image(OIIO::TypeDesc::UINT8, chunk.frames[i].data())) {
                chunk.error = oiioError(*out);
                return;
            }
            chunk.frames[i] = {};
            ++encoded;
        }
        if (!out->close() && chunk.error.empty()) chunk.error = oiioError(*out);
    } catch (const std::exception& e) {
        chunk.error = e.what();
    }
    chunk.frames = {};
}

void GifWriter::Impl::submitLast() {
    if (chunks.empty() || chunks.back()->frames.empty()) return;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (submitted == chunks.size()) return;
        queue.push_back(chunks.back());
        ++submitted;
    }
    changed.notify_all();
}

void GifWriter::Impl::reset() {
    {
        const std::lock_guard<std::mutex> lock(mutex);
        stopping = true;
    }
    changed.notify_all();
    for (std::thread& t : workers) t.join();
    workers.clear();
    chunks.clear();
    queue.clear();
    submitted = done = 0;
    frames = 0;
    encoded = 0;
    stopping = false;
    isOpen = false;
}

GifWriter::GifWriter() : m_impl(std::make_unique<Impl>()) {}

GifWriter::~GifWriter() = default;

void GifWriter::open(const std::filesystem::path& path, int width, int height, double framesPerSecond,
                     const ImageMetadata& metadata) {
    cancel();
    Impl& d = *m_impl;
    if (lowerExtension(path) != ".gif")
        throw Error(
            core::format(core::translate("kinema::io::ImageFile",
                                         "%1: an animation is written as GIF; the name must end in .gif"),
                         {path.string()}));
    if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
        throw Error(core::format(core::translate("kinema::io::ImageFile", "cannot write %1: bad size %2x%3"),
                                 {path.string(), std::to_string(width), std::to_string(height)}));
    if (!std::isfinite(framesPerSecond) || framesPerSecond <= 0.0 || framesPerSecond > 100.0)
        throw Error(core::format(
            core::translate(
                "kinema::io::ImageFile",
                "cannot write %1: bad frame rate %2 (more than 0, at most 100 frames per second)"),
            {path.string(), std::to_string(framesPerSecond)}));
    const auto probe = OIIO::ImageOutput::create("gif");
    if (!probe)
        throw IoError(
            core::format(core::translate("kinema::io::ImageFile", "cannot write %1: no GIF encoder (%2)"),
                         {path.string(), OIIO::geterror()}));
    if (!probe->supports("multiimage") || !probe->supports("appendsubimage") || !probe->supports("ioproxy"))
        throw IoError(core::format(
            core::translate("kinema::io::ImageFile",
                            "cannot write %1: this OpenImageIO's GIF output cannot write animations"),
            {path.string()}));
    d.path = path;
    d.delayCentiseconds = delayCentiseconds(framesPerSecond);
    d.spec = OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8);
    addMetadata(d.spec, metadata);
    // OpenImageIO takes the frame's duration as int(100 / fps) hundredths: half a hundredth more keeps the
    // rounded delay from being truncated to one less.
    d.spec.attribute("FramesPerSecond", static_cast<float>(100.0 / (d.delayCentiseconds + 0.5)));
    d.spec.attribute("oiio:LoopCount", 0);  // forever
    const std::size_t frameBytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
    d.chunkFrames = std::clamp<std::size_t>(kChunkBytes / frameBytes, 2, kMaxChunkFrames);
    // OpenImageIO's GIF encoder (its palette and dithering) takes about half a microsecond a pixel: the
    // chunks are encoded on every core at once (ExportBench).
    const unsigned cores = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
    for (unsigned i = 0; i < cores; ++i) d.workers.emplace_back([&d] { d.work(); });
    d.isOpen = true;
}

double GifWriter::frameSecondsFor(double framesPerSecond) {
    if (!std::isfinite(framesPerSecond) || framesPerSecond <= 0.0) return 0.0;
    return delayCentiseconds(framesPerSecond) / 100.0;
}

bool GifWriter::isOpen() const {
    return m_impl->isOpen;
}

double GifWriter::frameSeconds() const {
    return m_impl->delayCentiseconds / 100.0;
}

int GifWriter::frameCount() const {
    return m_impl->frames;
}

int GifWriter::encodedFrames() const {
    return m_impl->encoded;
}

bool GifWriter::waitForRoom(int timeoutMs) {
    Impl& d = *m_impl;
    std::unique_lock<std::mutex> lock(d.mutex);
    return d.changed.wait_for(lock, std::chrono::milliseconds(std::max(0, timeoutMs)),
                              [&d] { return d.hasRoom(); });
}

void GifWriter::addFrame(const PixelView& pixels) {
    Impl& d = *m_impl;
    if (!d.isOpen) throw Error("GIF frame added before open() or after finish()");
    checkPixels(d.path, pixels);
    if (pixels.width != d.spec.width || pixels.height != d.spec.height)
        throw Error(core::format(
            core::translate("kinema::io::ImageFile",
                            "cannot write %1: frame %2 is %3x%4, the animation %5x%6"),
            {d.path.string(), std::to_string(d.frames + 1), std::to_string(pixels.width),
             std::to_string(pixels.height), std::to_string(d.spec.width), std::to_string(d.spec.height)}));
    {
        std::unique_lock<std::mutex> lock(d.mutex);
        d.changed.wait(lock, [&d] { return d.hasRoom(); });
    }
    // A new chunk when the last is full or already with the encoders (waitForEncoding hands over a part).
    if (d.chunks.empty() || d.submitted == d.chunks.size()) d.chunks.push_back(std::make_shared<GifChunk>());
    // RGB from RGB or RGBA, rows packed.
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(pixels.width) * pixels.height * 3);
    for (int y = 0; y < pixels.height; ++y) {
        const std::uint8_t* from = pixels.data + y * pixels.stride();
        std::uint8_t* to = rgb.data() + static_cast<std::size_t>(y) * pixels.width * 3;
        if (pixels.channels == 3) {
            std::copy_n(from, static_cast<std::size_t>(pixels.width) * 3, to);
        } else {
            for (int x = 0; x < pixels.width; ++x) std::copy_n(from + x * 4, 3, to + x * 3);
        }
    }
    d.chunks.back()->frames.push_back(std::move(rgb));
    ++d.frames;
    if (d.chunks.back()->frames.size() == d.chunkFrames) d.submitLast();
}

bool GifWriter::waitForEncoding(int timeoutMs) {
    Impl& d = *m_impl;
    d.submitLast();
    std::unique_lock<std::mutex> lock(d.mutex);
    return d.changed.wait_for(lock, std::chrono::milliseconds(std::max(0, timeoutMs)),
                              [&d] { return d.done == d.submitted; });
}

void GifWriter::finish() {
    Impl& d = *m_impl;
    if (!d.isOpen) throw Error("GIF finished before open()");
    const std::string target = d.path.string();
    if (d.frames == 0) {
        d.reset();
        throw Error(core::format(
            core::translate("kinema::io::ImageFile", "cannot write %1: no frame to write"), {target}));
    }
    d.submitLast();
    {
        std::unique_lock<std::mutex> lock(d.mutex);
        d.changed.wait(lock, [&d] { return d.done == d.submitted; });
    }
    // One stream: the first chunk's header, screen descriptor and loop count, the metadata as comments (GIF's
    // only text: OpenImageIO reads the last as ImageDescription), every chunk's frames, a trailer.
    std::vector<unsigned char> bytes;
    try {
        for (std::size_t i = 0; i < d.chunks.size(); ++i) {
            const GifChunk& c = *d.chunks[i];
            if (!c.error.empty())
                throw IoError(core::format(core::translate("kinema::io::ImageFile", "cannot write %1: %2"),
                                           {target, c.error}));
            const auto [begin, end] = gifFrameBlocks(c.gif, target);
            if (i == 0) {
                bytes.insert(bytes.end(), c.gif.begin(), c.gif.begin() + static_cast<std::ptrdiff_t>(begin));
                for (const char* name : {"Software", "ImageDescription"}) {
                    const std::string text = d.spec.get_string_attribute(name);
                    if (!text.empty()) appendGifComment(bytes, text);
                }
            }
            bytes.insert(bytes.end(), c.gif.begin() + static_cast<std::ptrdiff_t>(begin),
                         c.gif.begin() + static_cast<std::ptrdiff_t>(end));
        }
    } catch (...) {
        d.reset();
        throw;
    }
    bytes.push_back(0x3B);
    d.reset();
    writeEncoded(target, bytes);
}

void GifWriter::cancel() {
    m_impl->reset();
}

}  // namespace kinema::io
