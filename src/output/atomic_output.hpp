#pragma once
// Every file a writer produces appears whole or not at all: it is written under a temporary name
// beside its final path (NAME.tmp.<pid>) and renamed over it (rename is atomic within one file
// system). A reader (ParaView polling a .pvd, a browser, a sweep that resumes) sees the old file or
// the new one. A failure (full disk, read-only or missing folder, a folder in the file's place) is an
// OutputError naming the path and the system's reason; the temporary is removed and the previous
// file is left as it was. Temporaries a kill -9 or a crash leaves behind are removed by the next
// run in that folder (remove_stale_temporaries); those alive when SIGINT, SIGTERM or SIGHUP ends
// the process are removed by the handlers of remove_temporaries_on_fatal_signals (docs/reliability.md).
#include <string>
#include <string_view>
#include <vector>

namespace drumdem::output {

// A temporary file beside `final_path`; commit() syncs it and renames it into place, and if commit()
// is never reached (an exception while writing), the destructor removes the temporary file. While
// the object lives, its temporary is known to the signal handlers (see below).
class AtomicTarget {
 public:
  explicit AtomicTarget(std::string final_path);
  AtomicTarget(const AtomicTarget&) = delete;
  AtomicTarget& operator=(const AtomicTarget&) = delete;
  ~AtomicTarget();

  const std::string& temporary_path() const { return tmp_; }
  const std::string& final_path() const { return final_; }
  void commit();  // throws OutputError naming the final path if the sync or the rename fails

 private:
  std::string final_, tmp_;
  int slot_ = -1;  // in the registry of live temporaries; -1: not registered (path too long, full)
  bool committed_ = false;
};

// Writes `bytes` to `path` atomically (temporary file, write, close, fsync, rename); with
// sync_folder, the folder is synced too so that the rename itself survives a power cut.
void write_bytes_atomically(const std::string& path, std::string_view bytes, bool sync_folder = false);
// The same for text files.
void write_text_atomically(const std::string& path, const std::string& text);

// The OutputError of a failed write: "cannot write PATH (REASON); the PATH there before, if any, is
// left as it was".
[[noreturn]] void fail_output(const std::string& path, const std::string& reason);

// Installs handlers for SIGINT, SIGTERM and SIGHUP (each only where its action is still the default:
// an ignored SIGHUP under nohup stays ignored) that remove the temporaries of the AtomicTargets alive
// at that moment and then end the process by the same signal, as the default action would. A
// handler installed later (a run's StopSignals) takes precedence while it is in place.
void remove_temporaries_on_fatal_signals();

// Removes the files NAME.tmp.<pid> in each folder (not its subfolders) whose process is no longer
// running, or is this one without a live AtomicTarget of that name: what a kill -9, a crash or a
// power cut left behind. A folder that does not exist is skipped. Returns the removed paths.
std::vector<std::string> remove_stale_temporaries(const std::vector<std::string>& folders);

}  // namespace drumdem::output
