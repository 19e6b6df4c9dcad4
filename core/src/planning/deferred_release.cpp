#include "m3plan/planning/deferred_release.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace m3plan::planning {
namespace {

/// One thread and a queue; started on first use, drained and joined at exit (a function-local
/// static, so it is destroyed before the libraries' statics the released objects may use).
class ReleaseThread {
 public:
  ReleaseThread() : thread_([this] { run(); }) {}
  ~ReleaseThread() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void add(std::shared_ptr<const void> object) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(object));
      ++added_;
    }
    wake_.notify_all();
  }
  void wait() {
    std::unique_lock lock(mutex_);
    const unsigned long long target = added_;
    done_.wait(lock, [&] { return released_ >= target; });
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      std::shared_ptr<const void> object = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      object.reset();  // the destructor runs here, without the lock
      lock.lock();
      ++released_;
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::deque<std::shared_ptr<const void>> queue_;
  unsigned long long added_ = 0, released_ = 0;
  bool stopping_ = false;
  std::thread thread_;  // last: started once the members it uses exist
};

ReleaseThread& releaseThread() {
  static ReleaseThread thread;
  return thread;
}

}  // namespace

void releaseLater(std::shared_ptr<const void> object) {
  if (object) releaseThread().add(std::move(object));
}

void waitForReleases() { releaseThread().wait(); }

}  // namespace m3plan::planning
