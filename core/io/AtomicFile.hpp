#pragma once
// All-or-nothing file output (DESIGN.md section 4: no partial output file is ever left behind).
// A writer fills a temporary file next to the target; only when it has succeeded and the data is
// on disk does the temporary replace the target in one rename. A crash, an exception or a full disk
// therefore leaves either the old target or the complete new one, never a torn file.
#include <functional>
#include <string>
#include <string_view>

namespace jamscope {

/// Calls writer(tmpPath) with a fresh, empty temporary file in the directory of path (unique name,
/// created with the usual permissions), fsyncs it and renames it over path.
///
/// On any failure the temporary is removed and the target is left untouched. A BadInput thrown by
/// the writer passes through unchanged (the content was wrong, not the system); every other
/// failure, including a writer's exception, becomes an IoError naming path and the reason.
void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmpPath)>& writer);

/// The common case: the whole file is prepared in memory, then written atomically. Writing the
/// bytes ourselves also keeps libraries away from the disk, so no library ever has to recover
/// from a failed write (see H5mdFile.cpp).
void writeFileAtomically(const std::string& path, std::string_view contents);

} // namespace jamscope
