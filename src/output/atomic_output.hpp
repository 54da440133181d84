#pragma once
// Every file a writer produces appears whole or not at all: it is written under a temporary name
// beside its final path and renamed over it (rename is atomic within one file system). A reader
// (ParaView polling a .pvd, a browser, a sweep that resumes) sees the old file or the new one.
#include <string>

namespace drumdem::output {

// A temporary file beside `final_path`; commit() renames it into place, and if commit() is never
// reached (an exception while writing), the destructor removes the temporary file.
class AtomicTarget {
 public:
  explicit AtomicTarget(std::string final_path);
  AtomicTarget(const AtomicTarget&) = delete;
  AtomicTarget& operator=(const AtomicTarget&) = delete;
  ~AtomicTarget();

  const std::string& temporary_path() const { return tmp_; }
  const std::string& final_path() const { return final_; }
  void commit();  // throws std::runtime_error naming the path if the rename fails

 private:
  std::string final_, tmp_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically (temporary file, flush, fsync, rename).
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace drumdem::output
