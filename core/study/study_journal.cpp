#include "core/study/study_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/util/input_error.h"

namespace nudge {

namespace fs = std::filesystem;

JournalContents ReadTrialJournal(const fs::path& file, bool repair) {
  JournalContents out;
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), std::nullopt, "", "cannot read the journal");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      // A partial last line: the study was killed while writing it.
      out.dropped_partial_line = true;
      if (repair) fs::resize_file(file, begin);
      break;
    }
    ++line;
    const std::string content = text.substr(begin, end - begin);
    begin = end + 1;
    if (content.empty()) continue;
    try {
      out.trials.push_back(StudyTrialRecordFromJson(nlohmann::json::parse(content)));
    } catch (const std::exception& e) {
      throw InputError(file.string(), line, "", std::string("not a trial record: ") + e.what());
    }
  }
  return out;
}

TrialJournalWriter::TrialJournalWriter(const fs::path& file) : file_(file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw fs::filesystem_error("cannot open the journal", file, std::error_code(errno, std::generic_category()));
}

TrialJournalWriter::~TrialJournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialJournalWriter::Append(const StudyTrialRecord& record) {
  const std::string line = TrialLine(record);
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fs::filesystem_error("cannot append to the journal", file_,
                                 std::error_code(errno, std::generic_category()));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0)
    throw fs::filesystem_error("cannot fsync the journal", file_, std::error_code(errno, std::generic_category()));
}

AsyncTrialJournal::AsyncTrialJournal(const fs::path& file) : writer_(file), thread_([this] { Loop(); }) {}

AsyncTrialJournal::~AsyncTrialJournal() {
  try {
    Close();
  } catch (...) {
  }
}

void AsyncTrialJournal::Push(const StudyTrialRecord& record) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(record);
  wake_.notify_one();
}

void AsyncTrialJournal::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    wake_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void AsyncTrialJournal::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (closing_) return;
      continue;
    }
    const StudyTrialRecord record = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      writer_.Append(record);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      queue_.clear();
      continue;
    }
    lock.lock();
  }
}

}  // namespace nudge
