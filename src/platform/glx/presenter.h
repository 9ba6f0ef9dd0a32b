#pragma once
// Shows a Framebuffer in an X drawable: converts its RGBA8 rows (bottom-up) to the visual's pixels in
// an XImage and puts it, through MIT-SHM when the display offers it (a local server) and plain
// XPutImage otherwise. SWGL_NO_SHM=1 in the environment forces XPutImage.

#include "context/framebuffer.h"

#include <X11/Xlib.h>
#include <X11/extensions/XShm.h>

#include <vector>

namespace swgl::platform::glx {

class Presenter {
  public:
    Presenter(Display* display, Drawable target, Visual* visual, int depth);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Puts the framebuffer's front colour buffer at the drawable's top-left corner and waits until the
    // server has it.
    void present(const context::Framebuffer& framebuffer);
    bool usesShm() const { return shmAttached_; }

  private:
    bool ensureImage(int width, int height);
    bool createShmImage(int width, int height);
    void createPlainImage(int width, int height);
    void destroyImage();
    void convert(const context::Framebuffer& framebuffer);

    Display* display_;
    Drawable target_;
    Visual* visual_;
    int depth_;
    GC gc_ = nullptr;
    XImage* image_ = nullptr;
    bool shmAllowed_;
    bool shmAttached_ = false;
    XShmSegmentInfo shmInfo_{};
    std::vector<char> plainPixels_; // the XImage's data when not in shared memory
};

} // namespace swgl::platform::glx
