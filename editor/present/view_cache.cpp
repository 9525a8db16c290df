#include "present/view_cache.hpp"

namespace articula::editor {

bool ViewCache::resize(int width, int height) {
    if (image_ && image_->width() == width && image_->height() == height) return false;
    image_.reset();
    image_ = std::make_unique<render::Framebuffer>(width, height, 0);
    return true;
}

}  // namespace articula::editor
