#pragma once
/// @file
/// Writing one file so that a reader never sees it half-written: the text goes to a fresh
/// temporary file beside it, which is renamed over the final name only when it is complete.
/// Every failure of the file system (ENOSPC, EFBIG, EACCES, EROFS, ...) is a ToolError naming
/// the file and the system's reason, and the temporary file is removed first.

#include <string>

#include "verify/io/tool_error.h"

namespace dynlift {

/// When the written data must be on the disk.
enum class Sync {
  now,        ///< fsync the file and its folder before returning
  by_caller,  ///< inside a staging folder: StagingFolder::commit() syncs the whole tree
};

/// Writes `text` to dir/name through `.name.tmp-PID` and a rename. Creates dir (and its
/// missing parents).
/// @param dir the folder of the file; created when missing.
/// @param name the file's name inside `dir`; an existing file of that name is replaced.
/// @param text the whole content.
/// @param sync whether to make the file and its name durable before returning.
/// @throws ToolError naming dir/name and the system's reason; nothing is left behind.
void writeFileAtomically(const std::string& dir, const std::string& name, const std::string& text,
                         Sync sync = Sync::now);

/// writeFileAtomically without the exception: 0, or the errno of the step that failed (the
/// temporary file is then removed). For callers that name the file differently in their message.
/// @param dir the folder of the file; created when missing.
/// @param name the file's name inside `dir`; an existing file of that name is replaced.
/// @param text the whole content.
/// @param sync whether to make the file and its name durable before returning.
/// @return 0 on success, else the errno of the failed step (mkdir, open, write, fdatasync,
///         close, rename or the folder's fsync).
int tryWriteFileAtomically(const std::string& dir, const std::string& name, const std::string& text, Sync sync);

/// `mkdir -p`.
/// @param path the folder to create with its missing parents; an existing folder is fine.
/// @throws ToolError naming the folder that could not be created.
void createFolders(const std::string& path);

/// fdatasync of one file or folder (opened read-only): its data and size, and for a folder its
/// entries.
/// @param path the file or folder to sync; a symbolic link is refused (O_NOFOLLOW).
/// @throws ToolError naming it when it cannot be opened or the sync fails (EINVAL, a file
///         system that cannot sync a folder, is accepted).
void syncPath(const std::string& path);

/// syncPath of every regular file and folder under `root`, the folders after their contents.
/// One syncfs first writes the whole tree in a single journal commit; the syncs per path then
/// only report write-back errors.
/// @param root the folder to sync, itself last; symbolic links inside are not followed.
/// @throws ToolError naming the first one that fails.
void syncTree(const std::string& root);

}  // namespace dynlift
