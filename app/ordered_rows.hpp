// Rows produced out of order by worker threads, written in their own order: row i goes out
// once rows 0 .. i-1 have (jetddp grid writes its cells this way, so a file holds a prefix of
// the grid at any time and its contents do not depend on the number of workers).
//
//   OrderedRows rows(cells.size());
//   rows.deliver(i, text);                       // a worker, any order (skipped: "")
//   rows.writeReady(file, [&](std::size_t i) { return !skip[i]; });   // the writer thread
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace jetddp {

// The ordered writer of the file header.
class OrderedRows {
 public:
  // For count rows.
  explicit OrderedRows(std::size_t count) : rows_(count), done_(count, false) {}

  // Row i is ready (called by a worker).
  void deliver(std::size_t i, std::string row) {
    const std::lock_guard<std::mutex> lock(mutex_);
    rows_[i] = std::move(row);
    done_[i] = true;
    changed_.notify_all();
  }
  // Wakes a waiting writer (a worker's error, an interrupt).
  void wake() {
    const std::lock_guard<std::mutex> lock(mutex_);
    changed_.notify_all();
  }

  // Waits up to `timeout` for a delivery, then writes every row of the ready prefix for which
  // counts(i) holds (the others are passed over) and flushes. Returns how many it wrote.
  template <class Counts>
  int waitAndWrite(std::ostream& out, Counts&& counts, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout);
    return writeLocked(out, counts);
  }
  // The same without waiting (after the workers have ended).
  template <class Counts>
  int writeReady(std::ostream& out, Counts&& counts) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return writeLocked(out, counts);
  }

  // Every row is written.
  bool complete() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return written_ == rows_.size();
  }

 private:
  template <class Counts>
  int writeLocked(std::ostream& out, Counts& counts) {
    int wrote = 0;
    for (; written_ < rows_.size() && done_[written_]; ++written_) {
      if (!counts(written_)) continue;
      out << rows_[written_];
      ++wrote;
    }
    out.flush();
    return wrote;
  }

  std::vector<std::string> rows_;
  std::vector<bool> done_;
  std::size_t written_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
};

}  // namespace jetddp
