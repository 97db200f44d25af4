// img.cpp - the C interface of img.h over OpenImageIO. The only C++ file.
#include "img.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

using namespace OIIO;

static bool fail(char *err, size_t n, const std::string &msg)
{
    std::snprintf(err, n, "%s", msg.c_str());
    return false;
}

static bool is_exr(const char *path)
{
    size_t n = std::strlen(path);
    return n >= 4 && strcasecmp(path + n - 4, ".exr") == 0;
}

// Temporary name beside path with its extension, so OIIO picks the format.
static std::string temp_name(const char *path)
{
    const char *dot = std::strrchr(path, '.');
    return std::string(path, dot ? size_t(dot - path) : std::strlen(path)) +
           ".tmp" + std::to_string(getpid()) + (dot ? dot : "");
}

// Closes out and renames tmp into place; on any failure removes tmp and
// says why, naming path.
static bool finish(ImageOutput *out, bool ok, const std::string &tmp,
                   const char *path, char *err, size_t errlen)
{
    if (!ok || !out->close()) {
        std::string e = out->geterror();
        std::remove(tmp.c_str());
        return fail(err, errlen, std::string(path) + ": " + e);
    }
    if (std::rename(tmp.c_str(), path) != 0) {
        std::remove(tmp.c_str());
        return fail(err, errlen,
                    std::string(path) + ": cannot rename into place");
    }
    return true;
}

extern "C" bool img_write(const char *path, int width, int height, int channels,
                          const float *pixels, char *err, size_t errlen)
{
    std::string tmp = temp_name(path);
    auto out = ImageOutput::create(path);
    if (!out)
        return fail(err, errlen,
                    std::string(path) +
                        ": no image writer: " + OIIO::geterror());
    bool exr = is_exr(path);
    ImageSpec spec(width, height, channels,
                   exr ? TypeDesc::FLOAT : TypeDesc::UINT8);
    if (exr)
        spec.attribute("compression", "zip");
    std::vector<float> clamped;
    const float *src = pixels;
    if (!exr) {
        // 8-bit data images: clamp to [0,1], NaN to 0, no transfer curve.
        size_t n = size_t(width) * size_t(height) * size_t(channels);
        clamped.resize(n);
        for (size_t i = 0; i < n; i++) {
            float v = pixels[i];
            clamped[i] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
        }
        src = clamped.data();
    }
    bool ok = out->open(tmp, spec) && out->write_image(TypeDesc::FLOAT, src);
    return finish(out.get(), ok, tmp, path, err, errlen);
}

extern "C" bool img_write_animation(const char *path, int width, int height,
                                    int channels, const float *const *frames,
                                    int count, int fps, char *err,
                                    size_t errlen)
{
    if (count < 1 || fps < 1)
        return fail(err, errlen, std::string(path) + ": no frames");
    auto out = ImageOutput::create(path);
    if (!out || !out->supports("multiimage") ||
        !out->supports("appendsubimage"))
        return fail(err, errlen,
                    std::string(path) + ": no animated image writer");
    // GIF is RGB: grey frames are written as three equal channels.
    int out_channels = channels == 1 ? 3 : channels;
    ImageSpec spec(width, height, out_channels, TypeDesc::UINT8);
    int rate[2] = {fps, 1};
    spec.attribute("FramesPerSecond", TypeRational, rate);
    spec.attribute("gif:LoopCount", 0); // 0: loop forever
    std::vector<ImageSpec> specs(size_t(count), spec);
    std::string tmp = temp_name(path);
    size_t n = size_t(width) * size_t(height) * size_t(channels);
    size_t rep = size_t(out_channels / channels);
    std::vector<float> clamped(n * rep);
    bool ok = out->open(tmp, count, specs.data());
    for (int f = 0; ok && f < count; f++) {
        for (size_t i = 0; i < n; i++) {
            float v = frames[f][i];
            v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
            for (size_t c = 0; c < rep; c++)
                clamped[i * rep + c] = v;
        }
        ok = (f == 0 || out->open(tmp, spec, ImageOutput::AppendSubimage)) &&
             out->write_image(TypeDesc::FLOAT, clamped.data());
    }
    return finish(out.get(), ok, tmp, path, err, errlen);
}

extern "C" bool img_read(const char *path, int *width, int *height,
                         int *channels, float **pixels, char *err,
                         size_t errlen)
{
    auto in = ImageInput::open(path);
    if (!in)
        return fail(err, errlen, std::string(path) + ": " + OIIO::geterror());
    const ImageSpec &spec = in->spec();
    size_t n =
        size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
    float *buf = static_cast<float *>(std::malloc(n * sizeof(float)));
    if (!buf ||
        !in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf)) {
        std::free(buf);
        return fail(err, errlen, std::string(path) + ": " + in->geterror());
    }
    *width = spec.width;
    *height = spec.height;
    *channels = spec.nchannels;
    *pixels = buf;
    return true;
}

extern "C" bool img_write_in(const char *dir, const char *name, int width,
                             int height, int channels, const float *pixels,
                             char *err, size_t errlen)
{
    std::string path = std::string(dir) + "/" + name;
    return img_write(path.c_str(), width, height, channels, pixels, err,
                     errlen);
}
