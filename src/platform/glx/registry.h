#pragma once
// The per-process GLX bookkeeping: for each Display a program opened, the configs of its screens, the
// visuals glXChooseVisual bound to configs, and its drawables; plus the set of live contexts, so that
// handles from the program can be checked. GLX is inherently process-global (any thread may pass any
// display or context), so this is the one registry object; every entry point holds its mutex for its
// whole work. A display's records are dropped by a close hook when the program calls XCloseDisplay.

#include "platform/glx/drawable_record.h"
#include "platform/glx/fb_config.h"
#include "platform/glx/glx_context.h"

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace swgl::platform::glx {

struct DisplayRecord {
    Display* display = nullptr;
    std::vector<ConfigList> screens;                 // configs per screen number
    std::map<VisualID, const Config*> chosenVisuals; // glXChooseVisual's binding of a visual to a config
    std::map<GLXDrawable, std::unique_ptr<DrawableRecord>> drawables;
};

class Registry {
  public:
    static Registry& instance();

    // Recursive: an X error handler of the program may call back into GLX while we wait on the server.
    std::recursive_mutex mutex;

    // The record of `display`, created (configs built, close hook set) on first use.
    DisplayRecord& display(Display* display);

    // The program's config handle checked against the display's configs; nullptr if it is not one.
    const Config* findConfig(Display* display, GLXFBConfig config);
    // The config a visual stands for: the one glXChooseVisual bound it to, else the first config that
    // uses the visual, else the default config of a usable visual of the same depth; nullptr if none.
    const Config* configForVisual(Display* display, const XVisualInfo* visual);

    DrawableRecord* findDrawable(Display* display, GLXDrawable id);
    DrawableRecord& addDrawable(std::unique_ptr<DrawableRecord> record);
    // Removes the drawable now if no context is bound to it, else once the last one lets go.
    void destroyDrawable(DrawableRecord& record);
    // Called when a context lets go of a drawable that may be pending destruction.
    void releaseDrawable(DrawableRecord& record);

    GlxContext* addContext(std::unique_ptr<GlxContext> context);
    bool isContext(GLXContext context) const { return contexts_.count(context) != 0; }
    void deleteContext(GlxContext* context);

  private:
    static int closeDisplayHook(Display* display, XExtCodes* codes);
    void forgetDisplay(Display* display);

    std::vector<std::unique_ptr<DisplayRecord>> displays_;
    std::set<GLXContext> contexts_;
};

} // namespace swgl::platform::glx
