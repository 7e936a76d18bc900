#include "passes/frame_tables.h"

namespace gbr {

void bindDeclaredTables(const PassResources& res) {
    for (const ImportedTable& t : kImportedTables) {
        if (res.declaresPhysical(t.resource))
            res.tableNamed(t.resource).bind(t.unit);
        else
            glBindTextureUnit(t.unit, 0);
    }
}

}  // namespace gbr
