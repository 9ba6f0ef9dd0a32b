#include "platform/glx/presenter.h"

#include <X11/Xutil.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <atomic>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace swgl::platform::glx {

namespace {

// XShmAttach fails asynchronously on a remote display (BadAccess); the only way to learn it is an
// error handler around an XSync. Xlib's handler is per process, so attaches are serialised here and
// the handler is restored at once. These two are the only globals of the presenter.
std::mutex shmTrapMutex;
std::atomic<bool> shmAttachFailed{false};

int recordShmError(Display*, XErrorEvent*) {
    shmAttachFailed = true;
    return 0;
}

bool shmWanted(Display* display) {
    const char* disabled = std::getenv("SWGL_NO_SHM");
    if (disabled && disabled[0] == '1') return false;
    return XShmQueryExtension(display);
}

// Where a mask's 8 bits start: red 0xff0000 -> 16.
int shiftOf(unsigned long mask) {
    return std::countr_zero(mask);
}

} // namespace

Presenter::Presenter(Display* display, Drawable target, Visual* visual, int depth)
    : display_(display), target_(target), visual_(visual), depth_(depth), shmAllowed_(shmWanted(display)) {
    gc_ = XCreateGC(display_, target_, 0, nullptr);
}

Presenter::~Presenter() {
    destroyImage();
    if (gc_) XFreeGC(display_, gc_);
}

void Presenter::present(const context::Framebuffer& framebuffer) {
    if (!ensureImage(framebuffer.width(), framebuffer.height())) return;
    convert(framebuffer);
    if (shmAttached_) {
        XShmPutImage(display_, target_, gc_, image_, 0, 0, 0, 0, framebuffer.width(), framebuffer.height(),
                     False);
    } else {
        XPutImage(display_, target_, gc_, image_, 0, 0, 0, 0, framebuffer.width(), framebuffer.height());
    }
    // The next frame rewrites the image: the server must have read it (for shared memory) and a
    // program reading the window back right after the swap expects to see the frame.
    XSync(display_, False);
}

bool Presenter::ensureImage(int width, int height) {
    if (image_ && image_->width == width && image_->height == height) return true;
    destroyImage();
    if (shmAllowed_ && createShmImage(width, height)) return true;
    shmAllowed_ = false; // once refused, not tried again for this drawable
    createPlainImage(width, height);
    return image_ != nullptr;
}

bool Presenter::createShmImage(int width, int height) {
    image_ = XShmCreateImage(display_, visual_, depth_, ZPixmap, nullptr, &shmInfo_, width, height);
    if (!image_) return false;
    const size_t bytes = static_cast<size_t>(image_->bytes_per_line) * height;
    shmInfo_.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
    if (shmInfo_.shmid < 0) {
        destroyImage();
        return false;
    }
    shmInfo_.shmaddr = image_->data = static_cast<char*>(shmat(shmInfo_.shmid, nullptr, 0));
    shmInfo_.readOnly = False;
    bool attached = false;
    if (shmInfo_.shmaddr != reinterpret_cast<char*>(-1)) {
        std::lock_guard lock(shmTrapMutex);
        shmAttachFailed = false;
        XSync(display_, False);
        XErrorHandler previous = XSetErrorHandler(recordShmError);
        XShmAttach(display_, &shmInfo_);
        XSync(display_, False);
        XSetErrorHandler(previous);
        attached = !shmAttachFailed;
    }
    // Marked for removal now: the segment goes away once both sides have detached, even if we crash.
    shmctl(shmInfo_.shmid, IPC_RMID, nullptr);
    shmAttached_ = attached;
    if (!attached) destroyImage();
    return attached;
}

void Presenter::createPlainImage(int width, int height) {
    image_ = XCreateImage(display_, visual_, depth_, ZPixmap, 0, nullptr, width, height, 32, 0);
    if (!image_) return;
    plainPixels_.assign(static_cast<size_t>(image_->bytes_per_line) * height, 0);
    image_->data = plainPixels_.data();
}

void Presenter::destroyImage() {
    if (!image_) return;
    if (shmAttached_) {
        XShmDetach(display_, &shmInfo_);
        XSync(display_, False);
        shmAttached_ = false;
    }
    if (shmInfo_.shmaddr && shmInfo_.shmaddr != reinterpret_cast<char*>(-1)) shmdt(shmInfo_.shmaddr);
    shmInfo_ = {};
    image_->data = nullptr; // not Xlib's to free: shared memory or plainPixels_
    XDestroyImage(image_);
    image_ = nullptr;
}

void Presenter::convert(const context::Framebuffer& framebuffer) {
    const int width = framebuffer.width(), height = framebuffer.height();
    const int redShift = shiftOf(visual_->red_mask), greenShift = shiftOf(visual_->green_mask);
    const int blueShift = shiftOf(visual_->blue_mask);
    // Bits of a 32-bit visual outside the colour masks hold alpha for compositors: keep it opaque.
    const uint32_t colorMasks =
        static_cast<uint32_t>(visual_->red_mask | visual_->green_mask | visual_->blue_mask);
    const uint32_t opaque = depth_ == 32 ? ~colorMasks : 0;
    const bool directWrite = image_->bits_per_pixel == 32 &&
                             (image_->byte_order == LSBFirst) == (std::endian::native == std::endian::little);
    for (int y = 0; y < height; ++y) {
        // GL rows go bottom-up, X rows top-down.
        const uint8_t* source = framebuffer.colorRow(context::ColorBuffer::Front, height - 1 - y);
        char* destination = image_->data + static_cast<size_t>(y) * image_->bytes_per_line;
        for (int x = 0; x < width; ++x) {
            const uint8_t* rgba = source + 4 * x;
            const uint32_t pixel = opaque | (uint32_t{rgba[0]} << redShift) |
                                   (uint32_t{rgba[1]} << greenShift) | (uint32_t{rgba[2]} << blueShift);
            if (directWrite)
                std::memcpy(destination + 4 * x, &pixel, 4);
            else
                XPutPixel(image_, x, y, pixel);
        }
    }
}

} // namespace swgl::platform::glx
