#include "server_process.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <csignal>
#include <cstdio>
#include <thread>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace clicker::testing {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {

// fork + exec with stdout (and stderr) on a pipe; returns the pid and the
// read end. `stdin_fd`: the child's stdin (-1: inherited).
std::pair<pid_t, int> spawn(const std::vector<std::string>& args, std::optional<unsigned long> open_files = {},
                            int stdin_fd = -1)
{
    int fds[2];
    if (::pipe(fds) != 0) {
        throw std::runtime_error("pipe failed");
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (stdin_fd >= 0) {
            ::dup2(stdin_fd, STDIN_FILENO);
            ::close(stdin_fd);
        }
        ::dup2(fds[1], STDOUT_FILENO);
        ::dup2(fds[1], STDERR_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        if (open_files) {
            const rlimit limit{*open_files, *open_files};
            if (::setrlimit(RLIMIT_NOFILE, &limit) != 0) {
                std::_Exit(126);
            }
        }
        std::vector<char*> argv;
        std::vector<std::string> copy(args);
        for (auto& a : copy) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        std::_Exit(127);
    }
    ::close(fds[1]);
    return {pid, fds[0]};
}

} // namespace

std::filesystem::path temp_dir(const std::string& tag)
{
    // Outside a test (SetUpTestSuite) there is no test name; the tag and pid suffice.
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return make_test_folder(std::filesystem::temp_directory_path() /
                            ("clicker-it-" + tag + "-" + std::to_string(::getpid()) + "-" +
                             (info ? info->name() : "suite")));
}

std::string clicker_binary()
{
    const char* other = std::getenv("CLICKER_SERVE_BINARY");
    return other != nullptr && *other != '\0' ? std::string(other) : std::string(CLICKER_BINARY);
}

void ServerOutput::append(const char* data, std::size_t n)
{
    constexpr std::size_t kept = 256 * 1024;
    std::lock_guard lock(mutex_);
    bytes_ += n;
    tail_.append(data, n);
    if (tail_.size() > 2 * kept) {
        tail_.erase(0, tail_.size() - kept);
    }
}

std::size_t ServerOutput::bytes() const
{
    std::lock_guard lock(mutex_);
    return bytes_;
}

std::string ServerOutput::tail() const
{
    std::lock_guard lock(mutex_);
    return tail_;
}

ServerProcess::ServerProcess(std::filesystem::path db_file, std::vector<std::string> extra_args, const std::string& listen)
    : ServerProcess(std::move(db_file), ServerOptions{std::move(extra_args), listen, std::nullopt, {}})
{
}

ServerProcess::ServerProcess(std::filesystem::path db_file, ServerOptions options) : db_file_(std::move(db_file))
{
    std::vector<std::string> args = options.launcher;
    args.insert(args.end(), {clicker_binary(), "serve", "--listen", options.listen, "--db", db_file_.string()});
    args.insert(args.end(), options.args.begin(), options.args.end());
    auto [pid, fd] = spawn(args, options.open_files);
    pid_ = pid;
    // Read stdout until the "listening on http://127.0.0.1:PORT/" line.
    FILE* out = ::fdopen(fd, "r");
    std::array<char, 512> line{};
    std::string seen;
    while (std::fgets(line.data(), static_cast<int>(line.size()), out) != nullptr) {
        const std::string text(line.data());
        seen += text;
        output_->append(text.data(), text.size());
        const std::string marker = "listening on http://127.0.0.1:";
        if (auto at = text.find(marker); at != std::string::npos) {
            port_ = static_cast<unsigned short>(std::stoi(text.substr(at + marker.size())));
            break;
        }
    }
    if (port_ == 0) {
        stop();
        throw std::runtime_error("clicker serve did not start:\n" + seen);
    }
    // Keep draining the pipe so the server never blocks on a full stdout;
    // what it prints is counted (a flood must not grow the log).
    std::thread([out, log = output_] {
        std::array<char, 4096> buf{};
        while (std::fgets(buf.data(), static_cast<int>(buf.size()), out) != nullptr) {
            log->append(buf.data(), std::strlen(buf.data()));
        }
        std::fclose(out);
    }).detach();
}

ServerProcess::~ServerProcess() { stop(); }

int ServerProcess::stop()
{
    if (pid_ <= 0) {
        return 0;
    }
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0) {
        // What the server said last (a sanitizer report, an error), for the failing test's log.
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        std::fprintf(stderr, "clicker serve exited with %d; its output ends:\n%s\n", code, output_->tail().c_str());
    }
    return code;
}

void ServerProcess::kill_hard()
{
    if (pid_ <= 0) {
        return;
    }
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
}

CommandResult run_clicker(const std::vector<std::string>& args)
{
    std::vector<std::string> argv{clicker_binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv);
}

CommandResult run_program(const std::vector<std::string>& argv, const std::string& input)
{
    int in[2] = {-1, -1};
    if (!input.empty()) {
        // Small inputs (a password line) fit the pipe's buffer: written before the child reads.
        if (::pipe(in) != 0 || ::write(in[1], input.data(), input.size()) != static_cast<ssize_t>(input.size())) {
            throw std::runtime_error("cannot pass stdin");
        }
        ::close(in[1]);
    }
    auto [pid, fd] = spawn(argv, std::nullopt, in[0]);
    if (in[0] >= 0) {
        ::close(in[0]);
    }
    CommandResult result;
    std::array<char, 4096> buf{};
    ssize_t n = 0;
    while ((n = ::read(fd, buf.data(), buf.size())) > 0) {
        result.output.append(buf.data(), static_cast<std::size_t>(n));
    }
    ::close(fd);
    int status = 0;
    ::waitpid(pid, &status, 0);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

http::response<http::string_body> http_get(unsigned short port, const std::string& target)
{
    asio::io_context ioc;
    beast::tcp_stream stream(ioc);
    stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    http::request<http::empty_body> req{http::verb::get, target, 11};
    req.set(http::field::host, "127.0.0.1");
    http::write(stream, req);
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(stream, buffer, res);
    beast::error_code ec;
    stream.socket().shutdown(tcp::socket::shutdown_both, ec);
    return res;
}

http::response<http::string_body> http_send(unsigned short port, http::verb verb, const std::string& target,
                                               const std::string& body, const std::string& cookie)
{
    asio::io_context ioc;
    tcp::socket socket(ioc);
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    http::request<http::string_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::content_type, "application/json");
    if (!cookie.empty()) {
        req.set(http::field::cookie, cookie);
    }
    req.body() = body;
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(socket, buffer, res);
    beast::error_code ec;
    socket.shutdown(tcp::socket::shutdown_both, ec);
    return res;
}

http::response<http::string_body> http_request(unsigned short port, http::verb verb, const std::string& target,
                                               const std::vector<std::pair<std::string, std::string>>& headers,
                                               const std::string& body)
{
    asio::io_context ioc;
    tcp::socket socket(ioc);
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    http::request<http::string_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    for (const auto& [k, v] : headers) {
        req.set(k, v);
    }
    req.body() = body;
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64 * 1024 * 1024);
    http::read(socket, buffer, parser);
    return parser.release();
}

std::string set_cookie_pair(const http::response<http::string_body>& res)
{
    const std::string set(res[http::field::set_cookie]);
    return set.substr(0, set.find(';'));
}

WsClient::WsClient(asio::io_context& ioc, unsigned short port, const std::string& cookie) : ioc_(ioc), ws_(ioc)
{
    ws_.next_layer().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    if (!cookie.empty()) {
        ws_.set_option(beast::websocket::stream_base::decorator(
            [cookie](beast::websocket::request_type& req) { req.set(http::field::cookie, cookie); }));
    }
    ws_.handshake("127.0.0.1", "/ws");
}

void WsClient::send(const std::string& text)
{
    ws_.text(true);
    ws_.write(asio::buffer(text));
}

std::string WsClient::read(std::chrono::milliseconds timeout, beast::error_code& error)
{
    error = {};
    bool done = false;
    ws_.async_read(buffer_, [&](beast::error_code ec, std::size_t) {
        error = ec;
        done = true;
    });
    ioc_.restart();
    ioc_.run_for(timeout);
    if (!done) {
        // Cancel the read and let its handler run before the buffer goes.
        ws_.next_layer().cancel();
        ioc_.restart();
        ioc_.run();
        error = asio::error::timed_out;
        return {};
    }
    if (error) {
        return {};
    }
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    return text;
}

std::string WsClient::read_until_type(const std::string& type, std::chrono::milliseconds timeout)
{
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        beast::error_code ec;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        std::string text = read(left, ec);
        if (ec) {
            return {};
        }
        const auto doc = nlohmann::json::parse(text, nullptr, false);
        if (!doc.is_discarded() && doc.value("type", "") == type) {
            return text;
        }
    }
    return {};
}

} // namespace clicker::testing
