#include "articula/io/atomic_output_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include "articula/io/pending_temp_files.hpp"
#include "atomic_paths.hpp"

namespace articula {

namespace {

std::string writeFailure(const std::string& path, const std::string& step, int err) {
    return "cannot write " + path + ": " + step + ": " + std::strerror(err);
}

using detail::directoryOf;
using detail::resolveTarget;

}  // namespace

// Buffers writes to a file descriptor and remembers the first error (the stream then goes
// bad, so a writer checking the stream stops).
class AtomicOutputStream::Buffer : public std::streambuf {
  public:
    Buffer(int fd, std::string path, bool direct)
        : fd_(fd), path_(std::move(path)), direct_(direct), storage_(1 << 16) {
        setp(storage_.data(), storage_.data() + storage_.size());
    }
    ~Buffer() override {
        if (fd_ >= 0) ::close(fd_);
    }

    const std::string& error() const { return error_; }

    // Flushes, fsyncs and closes; returns "" or the error.
    std::string finish() {
        if (sync() != 0) return error_;
        // A pipe or a terminal cannot be fsync'ed (EINVAL); /dev/full says ENOSPC on write.
        if (::fsync(fd_) != 0 && !(direct_ && (errno == EINVAL || errno == EROFS)))
            return writeFailure(path_, "fsync", errno);
        const int closed = ::close(fd_);
        fd_ = -1;
        if (closed != 0) return writeFailure(path_, "close", errno);
        return "";
    }

  protected:
    int_type overflow(int_type c) override {
        if (sync() != 0) return traits_type::eof();
        if (c != traits_type::eof()) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }

    int sync() override {
        if (!error_.empty()) return -1;
        const char* p = pbase();
        while (p < pptr()) {
            const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0) {
                if (errno == EINTR) continue;
                error_ = writeFailure(path_, "write", errno);
                return -1;
            }
            p += n;
        }
        setp(storage_.data(), storage_.data() + storage_.size());
        return 0;
    }

  private:
    int fd_;
    std::string path_;
    bool direct_;
    std::vector<char> storage_;
    std::string error_;
};

AtomicOutputStream::AtomicOutputStream(const std::string& path)
    : std::ostream(nullptr), path_(path), target_(resolveTarget(path)) {
    if (path.empty()) throw std::runtime_error("cannot write a file with an empty name");
    const detail::WritePlan plan = detail::planWrite(target_, path);
    int fd = -1;
    if (plan.direct) {
        fd = detail::openDirect(target_, path);
    } else {
        fd = detail::createTemp(target_, path, temp_);
        pending_ = std::make_unique<PendingTempFile>(temp_);
        try {
            if (plan.exists) detail::copyOwnerAndMode(fd, plan.target, path);
        } catch (...) {
            ::close(fd);
            ::unlink(temp_.c_str());
            throw;
        }
    }
    buffer_ = std::make_unique<Buffer>(fd, path, plan.direct);
    rdbuf(buffer_.get());
}

AtomicOutputStream::~AtomicOutputStream() {
    if (!committed_) {
        rdbuf(nullptr);
        buffer_.reset();  // closes the descriptor
        if (!temp_.empty()) ::unlink(temp_.c_str());
    }
}

std::string AtomicOutputStream::error() const {
    return buffer_ ? buffer_->error() : "";
}

void AtomicOutputStream::commit() {
    if (committed_) return;
    std::string err = buffer_->finish();
    if (err.empty() && !temp_.empty() && ::rename(temp_.c_str(), target_.c_str()) != 0)
        err = writeFailure(path_, "rename", errno);
    if (!err.empty()) {
        setstate(std::ios::badbit);
        rdbuf(nullptr);
        buffer_.reset();
        if (!temp_.empty()) ::unlink(temp_.c_str());
        committed_ = true;  // nothing left to clean up
        throw std::runtime_error(err);
    }
    committed_ = true;
    rdbuf(nullptr);
    buffer_.reset();
    if (!temp_.empty()) detail::syncDirectory(directoryOf(target_), path_);
}

}  // namespace articula
