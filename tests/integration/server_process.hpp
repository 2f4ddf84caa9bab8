#pragma once
// Runs `clicker serve` as a child process on an ephemeral port with its own
// database, for integration tests; stops it (SIGTERM) when destroyed.

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace clicker::testing {

// How to start a server beyond its database.
struct ServerOptions {
    std::vector<std::string> args;         // after --listen and --db
    std::string listen = "127.0.0.1:0";    // a fixed address, to restart a server where its clients expect it
    std::optional<unsigned long> open_files; // RLIMIT_NOFILE (soft and hard) of the child, as systemd's default would
    std::vector<std::string> launcher;       // a command the server runs under (e.g. setpriv as another user)
};

// What the server printed (stdout and stderr together): every byte counted,
// the last 256 KiB kept. Thread-safe (a thread drains the pipe).
class ServerOutput {
public:
    void append(const char* data, std::size_t n);
    [[nodiscard]] std::size_t bytes() const;
    [[nodiscard]] std::string tail() const;

private:
    mutable std::mutex mutex_;
    std::size_t bytes_ = 0;
    std::string tail_;
};

class ServerProcess {
public:
    // Starts the server and waits until it prints its address. `listen`: a
    // fixed address, to restart a server where its clients expect it.
    explicit ServerProcess(std::filesystem::path db_file, std::vector<std::string> extra_args = {},
                           const std::string& listen = "127.0.0.1:0");
    ServerProcess(std::filesystem::path db_file, ServerOptions options);
    ~ServerProcess();
    ServerProcess(const ServerProcess&) = delete;
    ServerProcess& operator=(const ServerProcess&) = delete;

    [[nodiscard]] unsigned short port() const { return port_; }
    [[nodiscard]] pid_t pid() const { return pid_; }
    [[nodiscard]] const std::filesystem::path& db_file() const { return db_file_; }
    [[nodiscard]] const ServerOutput& output() const { return *output_; }
    // Sends SIGTERM and waits; returns the exit status.
    int stop();
    // SIGKILL, as a crash or `kill -9` would: nothing is flushed or closed.
    void kill_hard();

private:
    std::filesystem::path db_file_;
    pid_t pid_ = -1;
    unsigned short port_ = 0;
    std::shared_ptr<ServerOutput> output_ = std::make_shared<ServerOutput>();
};

// The clicker binary the tests run: CLICKER_SERVE_BINARY when set (to run a
// suite against another build, e.g. an older commit's), else this build's.
[[nodiscard]] std::string clicker_binary();

// Runs a clicker subcommand to completion; returns its exit code and output.
struct CommandResult {
    int exit_code = -1;
    std::string output;
};
CommandResult run_clicker(const std::vector<std::string>& args);
// Any program (argv[0] a path), with `input` on its stdin.
CommandResult run_program(const std::vector<std::string>& argv, const std::string& input = "");

// One HTTP GET on a fresh connection.
boost::beast::http::response<boost::beast::http::string_body> http_get(unsigned short port, const std::string& target);

using WebSocket = boost::beast::websocket::stream<boost::asio::ip::tcp::socket>;

// A connected, handshaken WebSocket to /ws with a read timeout. `cookie`
// ("name=value", as set_cookie_pair returns it) is sent with the upgrade, as the
// browser sends the participant cookie.
class WsClient {
public:
    WsClient(boost::asio::io_context& ioc, unsigned short port, const std::string& cookie = "");
    void send(const std::string& text);
    // The next text message, or an empty string with `error` set on a close or timeout.
    std::string read(std::chrono::milliseconds timeout, boost::beast::error_code& error);
    // Reads until a message of the given type arrives (skipping others).
    std::string read_until_type(const std::string& type, std::chrono::milliseconds timeout);
    WebSocket& stream() { return ws_; }

private:
    boost::asio::io_context& ioc_;
    WebSocket ws_;
    boost::beast::flat_buffer buffer_;
};

std::filesystem::path temp_dir(const std::string& tag);

// One HTTP request with a JSON body (and a cookie, if given) on a fresh connection.
boost::beast::http::response<boost::beast::http::string_body>
http_send(unsigned short port, boost::beast::http::verb verb, const std::string& target, const std::string& body,
             const std::string& cookie = "");
// One HTTP request with the given headers on a fresh connection; the Host is
// 127.0.0.1:port, and answers up to 64 MiB (exports) are read.
boost::beast::http::response<boost::beast::http::string_body>
http_request(unsigned short port, boost::beast::http::verb verb, const std::string& target,
             const std::vector<std::pair<std::string, std::string>>& headers = {}, const std::string& body = "");
// The "name=value" part of a response's Set-Cookie.
std::string set_cookie_pair(const boost::beast::http::response<boost::beast::http::string_body>& res);

} // namespace clicker::testing
