#include "articula/render/framebuffer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "articula/render/gl.hpp"

namespace articula::render {
namespace {

unsigned attach(unsigned attachment, unsigned format, int samples, int width, int height) {
    unsigned buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    if (samples > 0)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    return buffer;
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples)
    : width_(width), height_(height), samples_(std::max(0, samples)) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
        throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is out of range (1..8192)");
    if (samples_ > 0) {
        glGenFramebuffers(1, &msFbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, msFbo_);
        msColour_ = attach(GL_COLOR_ATTACHMENT0, GL_RGBA8, samples_, width, height);
        msDepth_ =
            attach(GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, samples_, width, height);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            release();
            throw std::runtime_error("multisampled framebuffer is incomplete");
        }
    }
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    colour_ = attach(GL_COLOR_ATTACHMENT0, GL_RGBA8, 0, width, height);
    if (samples_ == 0)
        depth_ = attach(GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, 0, width, height);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw std::runtime_error(samples_ > 0 ? "resolve framebuffer is incomplete"
                                              : "framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Framebuffer::~Framebuffer() {
    release();
}

void Framebuffer::release() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const unsigned fbos[] = {msFbo_, fbo_};
    glDeleteFramebuffers(2, fbos);  // zeros are ignored
    const unsigned buffers[] = {msColour_, msDepth_, colour_, depth_};
    glDeleteRenderbuffers(4, buffers);
    msFbo_ = msColour_ = msDepth_ = fbo_ = colour_ = depth_ = 0;
}

void Framebuffer::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo());
    glViewport(0, 0, width_, height_);
}

Image Framebuffer::read() {
    if (samples_ > 0) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    Image image(width_, height_);
    // RGBA is the buffer's own layout, which Mesa copies as is; asking for RGB sends every
    // pixel through its format conversion (several ms a frame at 640x480 on llvmpipe).
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    rgba_.resize(std::size_t(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
    for (int y = 0; y < height_; ++y) {
        const std::uint8_t* src = &rgba_[std::size_t(height_ - 1 - y) * width_ * 4];
        std::uint8_t* dst = &image.rgb[std::size_t(y) * width_ * 3];
        for (int x = 0; x < width_; ++x, src += 4, dst += 3) {
            dst[0] = src[0];
            dst[1] = src[1];
            dst[2] = src[2];
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

void Framebuffer::blitToWindow(int x, int y) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace articula::render
