/*
 * image_io.cpp - hgl's picture file I/O on top of OpenImageIO 2.4.
 *
 * This is the only C++ in hgl, and it is not in libhgl itself: it is built
 * as a module of its own (libhgl-io.so) that image_io.c loads the first
 * time a picture is read or written, so that a GL program which never
 * touches a file does not load OpenImageIO and the couple of hundred
 * libraries behind it.  It exports hgl_io_module_write and
 * hgl_io_module_read, the two entry points of image_io.h, and keeps every
 * C++ thing (exceptions, std::string, OIIO objects) on this side: each
 * entry point catches everything and turns it into a -1 return plus a
 * message, so C callers never see an exception.
 *
 * Design of hgl_io_write:
 *
 *   - Writing goes to a temporary file in the SAME directory as the target,
 *     named ".<name>.tmp-<pid>-<counter>-<clock>.<ext>".  Keeping the
 *     extension makes OIIO choose the same format plugin it would choose
 *     for the real name; being in the same directory (same file system)
 *     makes the final rename() atomic.  The name is reserved with
 *     O_CREAT|O_EXCL first, so two writers (threads or processes) can never
 *     share a temporary file.
 *   - Only after OIIO has written and closed the file successfully is it
 *     renamed over the target.  Any failure (bad format, I/O error, disk
 *     full, exception) removes the temporary file, so the target is either
 *     the complete new picture or exactly what was there before - a reader
 *     (or a test comparing screenshots) never sees a half written file, and
 *     a failed write never destroys a previous good one.  (The file is not
 *     fsync()ed: this is atomic for other processes, not crash-durable.)
 *   - Conversions OIIO would otherwise do in format-specific ways are done
 *     here with one documented rule (see image_io.h): float -> 8 bit is
 *     clamp + round half up, channel counts a format cannot hold are mapped
 *     by a small table.  When no conversion is needed the caller's rows are
 *     passed straight to OIIO with their (possibly negative) row stride.
 *   - Alpha is written and read "unassociated": OIIO would otherwise
 *     un-premultiply on PNG/TIFF output and premultiply on input, which
 *     changes colour values whenever alpha < 1.  hgl stores what it is
 *     given.
 *   - A few OIIO 2.4 writers do not fail politely - JPEG larger than 65500
 *     pixels ends the process from inside libjpeg, 2-channel DPX hits an
 *     assertion - so those cases are refused here before OIIO is asked.
 */
#include "image_io.h"

#include <OpenImageIO/imageio.h>

#define HGL_IO_EXPORT __attribute__((visibility("default")))

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace {

/* ---- error reporting ------------------------------------------------ */

/* Copy msg into err (truncated, always NUL-terminated).  No allocation, so
 * it is safe to use from catch blocks. */
void put_err(char *err, size_t errlen, const char *msg) noexcept
{
    if (!err || errlen == 0)
        return;
    if (!msg)
        msg = "";
    size_t n = std::strlen(msg);
    if (n > errlen - 1)
        n = errlen - 1;
    std::memcpy(err, msg, n);
    err[n] = '\0';
}

/* OIIO messages often end in newlines and may hold several lines; make them
 * one line. */
std::string tidy(std::string s)
{
    for (char &c : s)
        if (c == '\n' || c == '\r')
            c = ' ';
    while (!s.empty() && s.back() == ' ')
        s.pop_back();
    if (s.empty())
        s = "unknown error";
    return s;
}

/* Thrown internally (and caught at the C boundary) to carry a message. */
struct io_error {
    std::string msg;
};

[[noreturn]] void fail(std::string msg)
{
    throw io_error{std::move(msg)};
}

/* ---- OIIO global set-up ---------------------------------------------- */

void oiio_init_once()
{
    static std::once_flag once;
    std::call_once(once, [] {
        /* hgl writes one picture at a time from the calling thread; there is
         * nothing to gain from OIIO's worker pool. */
        OIIO::attribute("threads", 1);
        /* Same for OpenEXR's own pool: -1 = do the work in the calling
         * thread (0 would mean one thread per core). */
        OIIO::attribute("exr_threads", -1);
    });
}

/* ---- sizes ----------------------------------------------------------- */

size_t sample_size(enum hgl_io_type t)
{
    return t == HGL_IO_FLOAT ? sizeof(float) : 1;
}

/* a * b, or false on size_t overflow */
bool mul_ok(size_t a, size_t b, size_t *r)
{
    if (a != 0 && b > SIZE_MAX / a)
        return false;
    *r = a * b;
    return true;
}

/* ---- format policy --------------------------------------------------- */

std::string lower(std::string s)
{
    for (char &c : s)
        if (c >= 'A' && c <= 'Z')
            c = char(c - 'A' + 'a');
    return s;
}

/* Bit n set = the format can store n-channel images (n = 1..4). */
using chan_set = unsigned;
constexpr chan_set CH(int n) { return 1u << n; }
constexpr chan_set CH_ANY = CH(1) | CH(2) | CH(3) | CH(4);

/* Channel layouts each format can store.  Formats not listed get CH_ANY
 * and OIIO reports whatever it cannot do.  (DPX must be listed: OIIO 2.4
 * aborts the process on 2-channel DPX instead of returning an error.) */
chan_set format_channels(const std::string &fmt, const std::string &ext)
{
    if (fmt == "pnm") {
        if (ext == "ppm")
            return CH(3);
        if (ext == "pgm" || ext == "pbm")
            return CH(1);
        return CH(1) | CH(3);
    }
    if (fmt == "jpeg")
        return CH(1) | CH(3);
    if (fmt == "hdr")
        return CH(3);
    if (fmt == "bmp" || fmt == "dpx" || fmt == "heif" || fmt == "jpeg2000")
        return CH(1) | CH(3) | CH(4);
    if (fmt == "gif" || fmt == "webp" || fmt == "iff")
        return CH(3) | CH(4);
    if (fmt == "zfile")
        return CH(1);
    return CH_ANY;
}

/* Channel count to store `c` channels in a format holding `set`; 0 if none
 * is acceptable.  See image_io.h for the rules. */
int choose_channels(int c, chan_set set)
{
    if (set & CH(c))
        return c;
    switch (c) {
    case 1: /* gray: replicate to RGB (opaque alpha if RGBA only) */
        if (set & CH(3)) return 3;
        if (set & CH(4)) return 4;
        return 0;
    case 2: /* gray+alpha: keep alpha if possible, else drop it */
        if (set & CH(4)) return 4;
        if (set & CH(1)) return 1;
        if (set & CH(3)) return 3;
        return 0;
    case 3: /* RGB: add opaque alpha, never turn colour into gray */
        if (set & CH(4)) return 4;
        return 0;
    case 4: /* RGBA: drop alpha, never turn colour into gray */
        if (set & CH(3)) return 3;
        return 0;
    default:
        return 0;
    }
}

/* Largest width/height a format can hold, checked before OIIO sees the
 * image: OIIO 2.4's JPEG writer terminates the whole process (libjpeg
 * error exit) instead of failing on images wider or taller than 65500, and
 * its GIF writer silently writes broken files past the format's 16-bit
 * limit.  Other formats report their limits through OIIO errors. */
int format_max_dimension(const std::string &fmt)
{
    if (fmt == "jpeg")
        return 65500;
    if (fmt == "gif")
        return 65535;
    return 0; /* no limit known here */
}

bool format_stores_float(const std::string &fmt)
{
    return fmt == "openexr" || fmt == "tiff" || fmt == "fits" || fmt == "dpx" ||
           fmt == "hdr" || fmt == "zfile";
}

/* The documented float -> 8 bit rule: NaN -> 0, clamp to [0,1], round
 * half up. */
unsigned char float_to_u8(float v)
{
    if (!(v > 0.0f)) /* also catches NaN */
        return 0;
    if (v >= 1.0f)
        return 255;
    return (unsigned char)(v * 255.0f + 0.5f);
}

/* One source pixel (pointer to its first sample) of either type; samples
 * are read as float (0..1 for uint8) or as bytes (float converted by the
 * rule above). */
struct src_pixel {
    const unsigned char *p;
    enum hgl_io_type type;

    float getf(int i) const
    {
        if (type == HGL_IO_FLOAT) {
            float v;
            std::memcpy(&v, p + size_t(i) * sizeof(float), sizeof v);
            return v;
        }
        return p[i] / 255.0f;
    }
    unsigned char getb(int i) const
    {
        if (type == HGL_IO_FLOAT)
            return float_to_u8(getf(i));
        return p[i];
    }
};

/* Which source channel feeds destination channel d (or -1 = opaque alpha),
 * for a source with sc channels and destination with dc channels. */
int channel_source(int sc, int dc, int d)
{
    const bool s_alpha = (sc == 2 || sc == 4);
    const bool d_alpha = (dc == 2 || dc == 4);
    const bool s_gray = (sc <= 2);
    const int d_color = d_alpha ? dc - 1 : dc; /* colour channels in dest */
    if (d < d_color) {
        if (s_gray)
            return 0;             /* gray replicated into every colour */
        return d;                 /* RGB -> RGB (dest is never gray here) */
    }
    /* d is the destination alpha channel */
    return s_alpha ? sc - 1 : -1;
}

/* ---- temporary file handling ----------------------------------------- */

struct temp_file {
    std::string name;
    bool armed = false;

    ~temp_file()
    {
        if (armed)
            ::unlink(name.c_str());
    }
};

std::atomic<unsigned long> temp_counter{0};

/* Split path into directory (with trailing '/', or "" for the current
 * directory), base name and lower-case extension (without the dot). */
void split_path(const std::string &path, std::string &dir, std::string &base,
                std::string &ext)
{
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) {
        dir.clear();
        base = path;
    } else {
        dir = path.substr(0, slash + 1);
        base = path.substr(slash + 1);
    }
    size_t dot = base.find_last_of('.');
    ext = dot == std::string::npos ? std::string() : lower(base.substr(dot + 1));
}

std::string temp_name(const std::string &dir, const std::string &base,
                      const std::string &ext)
{
    /* Keep the name well below NAME_MAX even for long target names. */
    std::string stem = base.size() > 96 ? base.substr(0, 96) : base;
    unsigned long n = temp_counter.fetch_add(1, std::memory_order_relaxed);
    unsigned long long clk = (unsigned long long)
        std::chrono::steady_clock::now().time_since_epoch().count();
    std::string name = dir + "." + stem + ".tmp-" + std::to_string((long)::getpid()) + "-" +
                       std::to_string(n) + "-" + std::to_string(clk % 1000000007ull);
    if (!ext.empty())
        name += "." + ext;
    return name;
}

/* Create a fresh, exclusive temporary file next to the target. */
void reserve_temp(temp_file &tmp, const std::string &path, const std::string &dir,
                  const std::string &base, const std::string &ext)
{
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = temp_name(dir, base, ext);
        int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            tmp.name = name;
            tmp.armed = true;
            return;
        }
        if (errno != EEXIST)
            fail("cannot write '" + path + "': cannot create a file in '" +
                 (dir.empty() ? std::string(".") : dir) + "': " + std::strerror(errno));
    }
    fail("cannot write '" + path + "': cannot find a free temporary file name");
}

/* ---- write ------------------------------------------------------------ */

void do_write(const char *cpath, int width, int height, int channels, int type_raw,
              const void *first_row, ptrdiff_t row_stride)
{
    if (!cpath)
        fail("invalid argument: path is NULL");
    const std::string path(cpath);
    if (path.empty())
        fail("invalid argument: path is empty");
    if (!first_row)
        fail("cannot write '" + path + "': pixel pointer is NULL");
    if (width <= 0 || height <= 0)
        fail("cannot write '" + path + "': invalid size " + std::to_string(width) + "x" +
             std::to_string(height));
    if (channels < 1 || channels > 4)
        fail("cannot write '" + path + "': invalid channel count " + std::to_string(channels) +
             " (must be 1..4)");
    if (type_raw != HGL_IO_UINT8 && type_raw != HGL_IO_FLOAT)
        fail("cannot write '" + path + "': invalid sample type " + std::to_string(type_raw));
    const enum hgl_io_type type = (enum hgl_io_type)type_raw;

    size_t row_bytes;
    if (!mul_ok(size_t(width), size_t(channels) * sample_size(type), &row_bytes) ||
        row_bytes > size_t(PTRDIFF_MAX))
        fail("cannot write '" + path + "': image too large");
    /* |row_stride| without overflow on PTRDIFF_MIN */
    size_t abs_stride = row_stride < 0 ? size_t(0) - size_t(row_stride) : size_t(row_stride);
    if (abs_stride < row_bytes)
        fail("cannot write '" + path + "': row stride " + std::to_string((long long)row_stride) +
             " is smaller than a row (" + std::to_string(row_bytes) + " bytes)");
    size_t span;
    if (!mul_ok(size_t(height - 1), abs_stride, &span) || span > size_t(PTRDIFF_MAX) - row_bytes)
        fail("cannot write '" + path + "': image too large");

    std::string dir, base, ext;
    split_path(path, dir, base, ext);
    if (base.empty() || base == "." || base == "..")
        fail("cannot write '" + path + "': not a file name");

    oiio_init_once();

    temp_file tmp;
    /* Pick the writer by the name the data will really be written to (the
     * temporary one, same extension). */
    std::string probe_name = temp_name(dir, base, ext);
    auto out = OIIO::ImageOutput::create(probe_name);
    if (!out) {
        (void)OIIO::geterror(); /* clear OIIO's pending message */
        fail("unknown image format for '" + path + "'");
    }
    const std::string fmt = out->format_name();

    const int max_dim = format_max_dimension(fmt);
    if (max_dim > 0 && (width > max_dim || height > max_dim))
        fail("cannot write '" + path + "': " + fmt + " images can be at most " +
             std::to_string(max_dim) + " pixels wide and high, not " + std::to_string(width) +
             "x" + std::to_string(height));

    const int out_ch = choose_channels(channels, format_channels(fmt, ext));
    if (out_ch == 0)
        fail("cannot write '" + path + "': " + fmt + " cannot store " + std::to_string(channels) +
             "-channel images");

    /* Sample type handed to OIIO and stored in the file. */
    enum hgl_io_type data_type = type;
    OIIO::TypeDesc file_type = OIIO::TypeDesc::UINT8;
    if (type == HGL_IO_FLOAT && format_stores_float(fmt)) {
        file_type = OIIO::TypeDesc::FLOAT;
    } else {
        data_type = HGL_IO_UINT8; /* float is converted here if needed */
        if (fmt == "openexr")
            file_type = OIIO::TypeDesc::HALF;
    }

    /* Repack when channels or sample type change; otherwise stream the
     * caller's rows with their own stride. */
    std::vector<unsigned char> packed;
    const void *data = first_row;
    OIIO::stride_t ystride = (OIIO::stride_t)row_stride;
    if (out_ch != channels || data_type != type) {
        const size_t out_px = size_t(out_ch) * sample_size(data_type);
        size_t out_row, total;
        if (!mul_ok(size_t(width), out_px, &out_row) ||
            !mul_ok(out_row, size_t(height), &total))
            fail("cannot write '" + path + "': image too large");
        packed.resize(total);
        const size_t in_px = size_t(channels) * sample_size(type);
        for (int y = 0; y < height; ++y) {
            const unsigned char *srow =
                (const unsigned char *)first_row + (ptrdiff_t)y * row_stride;
            unsigned char *drow = packed.data() + size_t(y) * out_row;
            for (int x = 0; x < width; ++x) {
                src_pixel sp{srow + size_t(x) * in_px, type};
                unsigned char *dp = drow + size_t(x) * out_px;
                for (int d = 0; d < out_ch; ++d) {
                    int s = channel_source(channels, out_ch, d);
                    if (data_type == HGL_IO_UINT8) {
                        dp[d] = s < 0 ? 255 : sp.getb(s);
                    } else {
                        float v = s < 0 ? 1.0f : sp.getf(s);
                        std::memcpy(dp + size_t(d) * sizeof(float), &v, sizeof v);
                    }
                }
            }
        }
        data = packed.data();
        ystride = (OIIO::stride_t)out_row;
    }

    OIIO::ImageSpec spec(width, height, out_ch, file_type);
    switch (out_ch) {
    case 1: spec.channelnames = {"Y"}; spec.alpha_channel = -1; break;
    case 2: spec.channelnames = {"Y", "A"}; spec.alpha_channel = 1; break;
    case 3: spec.channelnames = {"R", "G", "B"}; spec.alpha_channel = -1; break;
    default: spec.channelnames = {"R", "G", "B", "A"}; spec.alpha_channel = 3; break;
    }
    spec.attribute("oiio:UnassociatedAlpha", 1);

    reserve_temp(tmp, path, dir, base, ext);

    const OIIO::TypeDesc mem_type =
        data_type == HGL_IO_FLOAT ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    bool ok = out->open(tmp.name, spec);
    if (ok)
        ok = out->write_image(mem_type, data, OIIO::AutoStride, ystride);
    if (ok) {
        ok = out->close();
    } else {
        std::string why = tidy(out->geterror());
        out->close();
        (void)out->geterror();
        fail("cannot write '" + path + "': " + why);
    }
    if (!ok)
        fail("cannot write '" + path + "': " + tidy(out->geterror()));
    out.reset();

    if (::rename(tmp.name.c_str(), path.c_str()) != 0)
        fail("cannot write '" + path + "': cannot rename temporary file: " +
             std::strerror(errno));
    tmp.armed = false; /* it is the target now */
}

/* ---- read ------------------------------------------------------------- */

void do_read(const char *cpath, int want_raw, struct hgl_io_image *out)
{
    if (!out)
        fail("invalid argument: output image is NULL");
    if (!cpath)
        fail("invalid argument: path is NULL");
    const std::string path(cpath);
    if (path.empty())
        fail("invalid argument: path is empty");
    if (want_raw != HGL_IO_UINT8 && want_raw != HGL_IO_FLOAT)
        fail("cannot read '" + path + "': invalid sample type " + std::to_string(want_raw));
    const enum hgl_io_type want_type = (enum hgl_io_type)want_raw;

    oiio_init_once();

    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        fail("cannot read '" + path + "': " + tidy(OIIO::geterror()));

    const OIIO::ImageSpec &spec = in->spec();
    if (spec.deep)
        fail("cannot read '" + path + "': deep images are not supported");
    if (spec.depth > 1)
        fail("cannot read '" + path + "': volume images are not supported");
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        fail("cannot read '" + path + "': file has no pixels");

    const int w = spec.width, h = spec.height;
    const int nch = spec.nchannels > 4 ? 4 : spec.nchannels;
    size_t row, total;
    if (!mul_ok(size_t(w), size_t(nch) * sample_size(want_type), &row) ||
        !mul_ok(row, size_t(h), &total) || total > size_t(PTRDIFF_MAX))
        fail("cannot read '" + path + "': image too large");

    /* malloc (not new) because the C side frees it with free(). */
    std::unique_ptr<void, void (*)(void *)> pixels(std::malloc(total ? total : 1), std::free);
    if (!pixels)
        fail("cannot read '" + path + "': out of memory");

    const OIIO::TypeDesc t =
        want_type == HGL_IO_FLOAT ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    if (!in->read_image(0, 0, 0, nch, t, pixels.get()))
        fail("cannot read '" + path + "': " + tidy(in->geterror()));
    in->close();

    out->width = w;
    out->height = h;
    out->channels = nch;
    out->type = want_type;
    out->pixels = pixels.release();
}

/* The sample type exactly as the (C) caller passed it.  A C caller may pass
 * any int in an enum hgl_io_type, but in C++ loading an enum whose value is
 * outside its enumerators' range is undefined, so the bits are copied out
 * as an int and validated as such. */
int raw_type(const enum hgl_io_type *t) noexcept
{
    static_assert(sizeof(enum hgl_io_type) == sizeof(int), "enum hgl_io_type is not int-sized");
    int v;
    std::memcpy(&v, t, sizeof v);
    return v;
}

/* Run fn, converting every exception into -1 + message. */
template <class F>
int guarded(char *err, size_t errlen, const char *what, F fn) noexcept
{
    try {
        fn();
        put_err(err, errlen, "");
        return 0;
    } catch (const io_error &e) {
        put_err(err, errlen, e.msg.c_str());
    } catch (const std::bad_alloc &) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s: out of memory", what);
        put_err(err, errlen, buf);
    } catch (const std::exception &e) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s: internal error: %s", what, e.what());
        put_err(err, errlen, buf);
    } catch (...) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s: unknown internal error", what);
        put_err(err, errlen, buf);
    }
    return -1;
}

} // namespace

extern "C" HGL_IO_EXPORT int hgl_io_module_write(const char *path, int width, int height,
                                                int channels, enum hgl_io_type type,
                                                const void *first_row, ptrdiff_t row_stride,
                                                char *err, size_t errlen)
{
    return guarded(err, errlen, "image write", [&] {
        do_write(path, width, height, channels, raw_type(&type), first_row, row_stride);
    });
}

extern "C" HGL_IO_EXPORT int hgl_io_module_read(const char *path, enum hgl_io_type want_type,
                                               struct hgl_io_image *out, char *err,
                                               size_t errlen)
{
    if (out) {
        out->width = out->height = out->channels = 0;
        out->type = HGL_IO_UINT8;
        out->pixels = nullptr;
    }
    return guarded(err, errlen, "image read", [&] { do_read(path, raw_type(&want_type), out); });
}
