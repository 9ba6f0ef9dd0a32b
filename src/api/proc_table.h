#pragma once
// The table of every exported GL command, for OSMesaGetProcAddress / glXGetProcAddress and for
// tests. generated/gl_proc_table.cpp holds the entries (sorted by name); proc_table.cpp searches them.

namespace swgl::api {

struct ProcEntry {
    const char* name;      // "glBegin"
    void (*address)();     // the exported symbol: the implementation, or the stub's weak alias
    void (*stubAddress)(); // the generated stub, so address == stubAddress means "not implemented"
    int version;           // 10..15 for GL 1.0-1.5 core commands, 0 for later versions / extensions
};

// True when a hand-written definition overrides the generated stub.
bool isImplemented(const ProcEntry& entry);

// The implementation of GL command `name`, or nullptr when it is unknown or only a stub: what
// glXGetProcAddress and eglGetProcAddress hand out.
void (*implementedProc(const char* name))();

// The entry called `name`, or nullptr. Binary search: the table is sorted by name (strcmp order).
const ProcEntry* findProc(const char* name);

const ProcEntry* procTable();
int procCount();

} // namespace swgl::api
