#pragma once
// The one shape of the editor's background work (exports, the fit, thumbnails): a worker thread
// that runs a plain function of the job's input, the progress it reports, Cancel, and the
// result or error handed back to the editor's thread, which polls finished().
//
// Lifetime, by construction: the job owns its input, its result and its thread, and the thread
// is its last member, a std::jthread, so it is destroyed first: destroying a job asks the work
// to stop and joins before the input and the result are destroyed. The work is a function
// pointer (no captures), so it reaches only the input (const), the JobControl and what it
// returns: it cannot touch a derived class's members or the editor. A class deriving from a
// BackgroundJob (to name its result's parts) adds accessors only, never state the work uses.
//
// Failure: an exception from the work is the job's error (its what()), unless Cancel had been
// asked for, in which case the job is cancelled (the engine's cancel exceptions, FitCancelled,
// ExportCancelled..., and JobCancelled all land there; an error racing a Cancel is reported as
// the cancel the user asked for).
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

namespace articula::editor {

// Thrown by a work function to stop when JobControl::cancelRequested().
struct JobCancelled : std::exception {
    const char* what() const noexcept override { return "cancelled"; }
};

// What the editor's thread reads of a running job and the work writes (through its
// JobControl): progress as a fraction 0..1, optionally as counts (frames done / total), and
// the name of the step under way.
class JobProgress {
  public:
    double fraction() const { return fraction_; }
    std::size_t done() const { return done_; }
    std::size_t total() const { return total_; }
    std::string step() const {
        std::lock_guard lock(mutex_);
        return step_;
    }

  private:
    friend class JobControl;
    std::atomic<double> fraction_{0.0};
    std::atomic<std::size_t> done_{0}, total_{0};
    mutable std::mutex mutex_;
    std::string step_;
};

// The work's side of its job: whether Cancel was asked for, and where progress goes.
class JobControl {
  public:
    JobControl(JobProgress& progress, std::stop_token stop)
        : progress_(progress), stop_(std::move(stop)) {}
    bool cancelRequested() const { return stop_.stop_requested(); }
    void throwIfCancelled() const {
        if (cancelRequested()) throw JobCancelled();
    }
    void setProgress(double fraction) { progress_.fraction_ = fraction; }
    // Counts: the fraction is done / total (0 while total is 0).
    void setProgress(std::size_t done, std::size_t total) {
        progress_.total_ = total;
        progress_.done_ = done;
        progress_.fraction_ = total ? double(done) / double(total) : 0.0;
    }
    void setStep(std::string_view step) {
        std::lock_guard lock(progress_.mutex_);
        progress_.step_ = std::string(step);
    }

  private:
    JobProgress& progress_;
    std::stop_token stop_;
};

// Input: what the work reads (a copy taken on the editor's thread when the job starts).
// Result: what it hands back on success (default-constructible and movable).
template <class Input, class Result>
class BackgroundJob {
  public:
    using Work = Result (*)(const Input& input, JobControl& control);

    BackgroundJob(Input input, Work work)  // starts the thread
        : input_(std::move(input)),
          thread_([this, work](std::stop_token stop) { run(work, std::move(stop)); }) {}
    ~BackgroundJob() = default;  // thread_ first: asks the work to stop and joins
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    void cancel() { thread_.request_stop(); }
    bool finished() const { return finished_; }
    double progress() const { return progress_.fraction(); }  // 0..1
    std::string step() const { return progress_.step(); }     // "" when the work names none
    const JobProgress& progressDetail() const { return progress_; }
    const Input& input() const { return input_; }

    // After finished(): what happened. error() is "" on success and on cancel; result() is
    // the work's return value on success (default-constructed otherwise).
    bool cancelled() const { return cancelled_; }
    const std::string& error() const { return error_; }
    const Result& result() const { return result_; }
    Result takeResult() { return std::move(result_); }

  private:
    void run(Work work, std::stop_token stop) {
        try {
            JobControl control(progress_, stop);
            result_ = work(input_, control);
        } catch (const std::exception& e) {
            if (stop.stop_requested())
                cancelled_ = true;
            else
                error_ = e.what();
        } catch (...) {
            if (stop.stop_requested())
                cancelled_ = true;
            else
                error_ = "unknown error";
        }
        finished_ = true;  // publishes result_ and error_ (sequentially consistent)
    }

    // Constructed in this order before the thread starts; destroyed after it is joined.
    const Input input_;
    Result result_{};
    std::string error_;
    std::atomic<bool> finished_{false}, cancelled_{false};
    JobProgress progress_;
    std::jthread thread_;  // last: destroyed (stop + join) before everything above
};

}  // namespace articula::editor
