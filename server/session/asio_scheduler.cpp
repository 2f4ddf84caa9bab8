#include "server/session/asio_scheduler.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

namespace clicker::session {

namespace {

class AsioTimer final : public Timer {
public:
    explicit AsioTimer(const boost::asio::strand<boost::asio::any_io_executor>& strand) : timer_(strand) {}

    void wait_until(SteadyTime deadline, std::function<void()> fn) override
    {
        // A generation number, so a wait replaced or cancelled after its
        // handler was already queued still never runs.
        const auto generation = ++generation_;
        timer_.expires_at(deadline);
        timer_.async_wait([this, generation, fn = std::move(fn)](boost::system::error_code ec) {
            if (!ec && generation == generation_) {
                fn();
            }
        });
    }

    void cancel() override
    {
        ++generation_;
        timer_.cancel();
    }

    ~AsioTimer() override { timer_.cancel(); }
    AsioTimer(const AsioTimer&) = delete;
    AsioTimer& operator=(const AsioTimer&) = delete;

private:
    boost::asio::steady_timer timer_;
    std::uint64_t generation_ = 0;
};

} // namespace

AsioScheduler::AsioScheduler(boost::asio::any_io_executor executor) : strand_(boost::asio::make_strand(executor)) {}

SteadyTime AsioScheduler::now() const { return std::chrono::steady_clock::now(); }

std::int64_t AsioScheduler::wall_now_us() const { return steady_clock_source().wall_now_us(); }

void AsioScheduler::post(std::function<void()> fn) { boost::asio::post(strand_, std::move(fn)); }

std::unique_ptr<Timer> AsioScheduler::make_timer() { return std::make_unique<AsioTimer>(strand_); }

} // namespace clicker::session
