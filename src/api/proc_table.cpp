#include "api/proc_table.h"

#include <algorithm>
#include <cstring>

namespace swgl::api {

bool isImplemented(const ProcEntry& entry) {
    return entry.address != entry.stubAddress;
}

const ProcEntry* findProc(const char* name) {
    if (name == nullptr) return nullptr;
    const ProcEntry* first = procTable();
    const ProcEntry* last = first + procCount();
    const ProcEntry* found = std::lower_bound(first, last, name, [](const ProcEntry& entry, const char* key) {
        return std::strcmp(entry.name, key) < 0;
    });
    return (found != last && std::strcmp(found->name, name) == 0) ? found : nullptr;
}

void (*implementedProc(const char* name))() {
    const ProcEntry* entry = findProc(name);
    return entry && isImplemented(*entry) ? entry->address : nullptr;
}

} // namespace swgl::api
