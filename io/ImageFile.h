#pragma once
// Image files through OpenImageIO: a still image as PNG, JPEG or TIFF (chosen by the file's extension) and
// an animated GIF written frame by frame. Both are written atomically: the encoded file is made in memory and
// goes to disk through io/AtomicFile.h (a temporary beside the target, fsync, rename), so a failed or
// cancelled write leaves neither a half file nor a temporary, and an existing file stays as it was.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace kinema::io {

/// 8-bit pixels in memory (not owned): `height` rows from the top, each `width` pixels of `channels`
/// (3: RGB, 4: RGBA) bytes, rows `rowBytes` apart (0: packed, width * channels).
struct PixelView {
    const std::uint8_t* data = nullptr;
    int width = 0;
    int height = 0;
    int channels = 3;
    std::ptrdiff_t rowBytes = 0;
    /// The distance between rows, bytes.
    std::ptrdiff_t stride() const {
        return rowBytes != 0 ? rowBytes : static_cast<std::ptrdiff_t>(width) * channels;
    }
};

/// What an image file says about itself (the "Software" and "ImageDescription" attributes: PNG text chunks,
/// TIFF tags, the JPEG comment and EXIF). Empty strings are not written.
struct ImageMetadata {
    std::string software;     ///< "Kinema 0.1.0"
    std::string description;  ///< what it shows: "walk.bvh, frame 120 (1.000 s), surfaces, side view"
};

enum class ImageFormat { Png, Jpeg, Tiff };

/// The format `path`'s extension names, case-insensitive: .png, .jpg/.jpeg, .tif/.tiff. Throws kinema::Error
/// naming the path and listing the supported extensions for any other (or none).
ImageFormat imageFormatFor(const std::filesystem::path& path);
/// ".png, .jpg, .jpeg, .tif, .tiff".
std::string supportedImageExtensions();

/// Writes `pixels` to `path` as the image format its extension names, with `metadata`, atomically (JPEG
/// keeps no alpha: an RGBA view is written as RGB). Throws kinema::Error naming the path for an unsupported
/// extension or empty pixels, kinema::IoError naming it when it cannot be written (no folder, no
/// permission, disk full); the target is then as it was and no temporary is left.
void writeImageFile(const std::filesystem::path& path, const PixelView& pixels,
                    const ImageMetadata& metadata = {});

/// An animated GIF written frame by frame (OpenImageIO's GIF output: each frame one subimage, a palette of
/// its own, looping forever; the metadata as comment extensions, which OpenImageIO reads back as
/// ImageDescription). The frames are encoded as they come, in runs of a few frames on a thread per
/// core (the encoder takes about half a microsecond a pixel), kept compressed in memory and joined in order;
/// the file appears at `path` only when finish() succeeds. Destroying the writer before (or cancel())
/// discards it. Use it from one thread.
class GifWriter {
public:
    GifWriter();
    ~GifWriter();
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    /// Starts a GIF of `width` x `height` pixels shown at `framesPerSecond`. GIF counts a frame's duration in
    /// hundredths of a second: the rate kept is 100 / round(100 / framesPerSecond) (15 fps: 7/100 s, 14.3
    /// fps), see frameSeconds(). Throws kinema::Error naming the path for a bad size or rate, or a path that
    /// does not end in .gif (case-insensitive); IoError when OpenImageIO cannot start the file.
    void open(const std::filesystem::path& path, int width, int height, double framesPerSecond,
              const ImageMetadata& metadata = {});
    bool isOpen() const;
    /// How long a frame of a GIF made at `framesPerSecond` shows, seconds: 1/100 s steps, at least 2/100 (50
    /// fps; browsers show faster frames at 1/10 s).
    static double frameSecondsFor(double framesPerSecond);
    /// How long each frame shows, seconds (a multiple of 1/100 s, at least 2/100: viewers slow faster ones).
    double frameSeconds() const;
    /// Appends one frame of the open size (RGB or RGBA; alpha is ignored), copied. Waits while the encoders
    /// hold as many frames as they keep (a few per core): see waitForRoom. Throws kinema::Error naming the
    /// path when the size differs or nothing is open.
    void addFrame(const PixelView& pixels);
    /// Waits at most `timeoutMs` until addFrame() can take a frame at once; true when it can. (A UI thread
    /// waits in slices, handling its events between them.)
    bool waitForRoom(int timeoutMs);
    /// Frames added so far, and of them encoded.
    int frameCount() const;
    int encodedFrames() const;
    /// Waits at most `timeoutMs` until every frame added is encoded; true then (finish() will not wait).
    bool waitForEncoding(int timeoutMs);
    /// Ends the GIF (waiting for the encoders) and writes it to the path atomically. Throws kinema::Error
    /// naming the path without any frame, IoError when a frame could not be encoded or the file cannot be
    /// written (nothing at the path then; an older file stays).
    void finish();
    /// Discards what was encoded; nothing is written.
    void cancel();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace kinema::io
