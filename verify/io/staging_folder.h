#pragma once
/// @file
/// A command's whole result, written off to the side and moved into place only when complete:
/// all of it or nothing.
///
/// The staging folder is `<parent>/.<name>.partial-<pid>` beside the target, so that the final
/// renames stay on one file system. Its first file is the marker `.dynlift-staging`, holding
/// the PID and the start time of the process that writes it (ProcessIdentity), so that PID
/// reuse cannot fool a later run. Cleaning up:
/// - a watchdog process removes the staging folder if this process dies before commit()
///   (SIGKILL included: it waits on a pipe that the kernel closes when we die);
/// - when the watchdog died too (the whole process group was killed), the next run for the same
///   target removes every `.<name>.partial-*` folder whose marker names a process that is gone;
/// - a folder without a valid marker is never removed, whatever its name.
///
/// Committing, in one of two ways:
/// - Commit::merge moves each file into the target (created if needed), replacing files of the
///   same name and keeping everything else; when one move fails, the moves already made are
///   undone, so the target holds all of the new files or none of them;
/// - Commit::replace puts the staging folder in place of the target as a whole, by
///   renameat2(RENAME_NOREPLACE) when there is no target, or by RENAME_EXCHANGE with an earlier
///   result, which is then checked again (it must carry the owner's marker or be empty; if it
///   does not, it is swapped back). A folder or file that appeared at the target while the
///   command ran is never removed: the finished result is left beside it as
///   `<target>.dynlift-new-<pid>` and commit() throws a ToolError that says so.

#include <string>
#include <vector>

#include "verify/io/process_identity.h"

namespace dynlift {

/// The marker file of a staging folder.
constexpr const char* kStagingMarker = ".dynlift-staging";

/// One result being written: a staging folder beside the target with its marker and its
/// watchdog, moved into place by commit() and removed otherwise (see the file comment).
class StagingFolder {
 public:
  /// How commit() puts the result in place.
  enum class Commit {
    merge,    ///< move each file into the target, keeping its other files
    replace   ///< put the whole staging folder in place of the target
  };

  /// Checks the target (checkTarget), creates its missing parent folders, removes stale staging
  /// folders of dead runs, and creates the staging folder with its marker and its watchdog.
  /// @param target the folder that receives the result; relative to the working folder or
  ///        absolute.
  /// @param commit how commit() will put the result in place.
  /// @param owner_marker for Commit::replace: the file by which a folder is one that this
  ///        command wrote (and so may be replaced); it must be written into the staging folder.
  /// @throws InputError (checkTarget), ToolError (the file system refused, /proc unreadable, or
  ///         the watchdog could not be started); the parent folders created are removed again.
  StagingFolder(const std::string& target, Commit commit, const std::string& owner_marker = "");
  /// Without commit(): removes the staging folder and the parent folders it created.
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  /// Throws InputError unless the target can take a result: for Commit::merge, absent or a
  /// folder (a symbolic link to one included), with no existing non-folder on its path; for
  /// Commit::replace, absent, an empty folder, or a folder holding `owner_marker`, and neither a
  /// symbolic link nor a mount point. Call it before any work, so bad input writes nothing.
  /// @param target the folder that is to receive the result.
  /// @param commit how the result will be put in place.
  /// @param owner_marker for Commit::replace: the file that marks a folder as this command's.
  /// @throws InputError naming the output folder and the rule it breaks; ToolError when the
  ///         target cannot be inspected (lstat fails other than ENOENT / ENOTDIR).
  static void checkTarget(const std::string& target, Commit commit, const std::string& owner_marker = "");

  /// @return the staging folder (absolute), where files are written before commit().
  const std::string& path() const { return path_; }
  /// @return the target (absolute, normalised; for Commit::merge a symbolic link is resolved).
  const std::string& target() const { return target_; }

  /// Writes `text` to `relative` (e.g. "design/paper.json") inside the staging folder.
  /// Not synced here: commit() syncs the whole tree at once.
  /// @param relative the file's path relative to the target; its folders are created.
  /// @param text the whole content.
  /// @throws ToolError naming the file by its final path and the system's reason.
  void writeFile(const std::string& relative, const std::string& text);

  /// Syncs the staging folder to disk and moves it into place (see the file comment).
  /// @throws ToolError; the target is then as it was before (merge), or untouched with the
  ///         result beside it (replace, when the target appeared meanwhile).
  void commit();

 private:
  void commitMerge();
  void commitReplace();
  void setAside(const std::string& why);
  void stopWatchdog();
  std::string target_, path_, owner_marker_;
  Commit commit_;
  bool committed_ = false;
  std::vector<std::string> created_parents_;  ///< folders that we created, outermost first
  int watchdog_fd_ = -1;
  int watchdog_pid_ = -1;
};

/// One file of a result: its path relative to the target, and its text.
struct ResultFile {
  std::string relative,  ///< path relative to the target, e.g. "design/paper.json"
      text;              ///< the whole content
};

/// Writes `files` into `target` through a staging folder, all of them or none
/// (Commit::merge: other files in `target` are kept).
/// @param target the folder that receives the files; created with its parents when absent.
/// @param files the files to write.
/// @throws InputError (checkTarget), ToolError (the file system refused; nothing was changed).
void writeResultFiles(const std::string& target, const std::vector<ResultFile>& files);

/// Where commit() leaves a replace-result when the target appeared meanwhile.
/// @param target the target, as given to StagingFolder.
/// @param pid the PID of the process that ran the command.
/// @return `<target>.dynlift-new-<pid>` with `target` absolute and normalised; commit() appends
///         `.1`, `.2`, ... when that name is taken.
std::string setAsidePath(const std::string& target, long pid);

}  // namespace dynlift
