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

extern "C" bool img_write(const char *path, int width, int height, int channels,
                          const float *pixels, char *err, size_t errlen)
{
    // Temporary name keeps the real extension so OIIO picks the format.
    const char *dot = std::strrchr(path, '.');
    std::string tmp =
        std::string(path, dot ? size_t(dot - path) : std::strlen(path)) +
        ".tmp" + std::to_string(getpid()) + (dot ? dot : "");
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
    if (!out->open(tmp, spec) || !out->write_image(TypeDesc::FLOAT, src) ||
        !out->close()) {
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
