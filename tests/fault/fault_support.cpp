#include "fault_support.hpp"

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace clicker::fault {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;

std::size_t raise_own_open_file_limit()
{
    rlimit limit{};
    ::getrlimit(RLIMIT_NOFILE, &limit);
    if (limit.rlim_cur < limit.rlim_max) {
        limit.rlim_cur = limit.rlim_max;
        ::setrlimit(RLIMIT_NOFILE, &limit);
        ::getrlimit(RLIMIT_NOFILE, &limit);
    }
    return static_cast<std::size_t>(limit.rlim_cur);
}

tcp::socket connect_from(asio::io_context& ioc, unsigned short port, const std::string& source)
{
    tcp::socket socket(ioc);
    socket.open(tcp::v4());
    socket.bind(tcp::endpoint(asio::ip::make_address(source), 0));
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    return socket;
}

std::vector<tcp::socket> idle_connections(asio::io_context& ioc, unsigned short port, std::size_t n,
                                          const std::string& source)
{
    std::vector<tcp::socket> held;
    held.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        try {
            held.push_back(connect_from(ioc, port, source));
        } catch (const std::exception&) {
            break;
        }
    }
    return held;
}

double cpu_seconds(pid_t pid)
{
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Fields after the command (which may hold spaces) start after its ')'.
    const auto close = text.rfind(')');
    if (close == std::string::npos) {
        return 0.0;
    }
    std::istringstream fields(text.substr(close + 2));
    std::string field;
    unsigned long long utime = 0;
    unsigned long long stime = 0;
    // state is field 3; utime and stime are fields 14 and 15.
    for (int i = 3; i <= 15 && fields >> field; ++i) {
        if (i == 14) {
            utime = std::stoull(field);
        } else if (i == 15) {
            stime = std::stoull(field);
        }
    }
    return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

std::optional<double> healthz_seconds(unsigned short port, std::chrono::milliseconds timeout, const std::string& source)
{
    asio::io_context ioc;
    beast::tcp_stream stream(ioc);
    const auto started = std::chrono::steady_clock::now();
    bool ok = false;
    http::request<http::empty_body> req{http::verb::get, "/healthz", 11};
    req.set(http::field::host, "127.0.0.1");
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    stream.expires_after(timeout);
    stream.socket().open(tcp::v4());
    beast::error_code bind_ec;
    stream.socket().bind(tcp::endpoint(asio::ip::make_address(source), 0), bind_ec);
    stream.async_connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), [&](beast::error_code ec) {
        if (ec) {
            return;
        }
        http::async_write(stream, req, [&](beast::error_code wec, std::size_t) {
            if (wec) {
                return;
            }
            http::async_read(stream, buffer, res, [&](beast::error_code rec, std::size_t) {
                ok = !rec && res.result() == http::status::ok;
            });
        });
    });
    ioc.run();
    if (!ok) {
        return std::nullopt;
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

void add_researcher(const std::filesystem::path& db_file, const std::string& name, const std::string& password)
{
    const std::string command = "printf '%s\\n' '" + password + "' | " + clicker::testing::clicker_binary() +
                                " admin add-user " + name + " --db '" + db_file.string() + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
        throw std::runtime_error("clicker admin add-user " + name + " failed");
    }
}

bool closed_by_peer(asio::io_context& ioc, tcp::socket& socket, std::chrono::milliseconds timeout)
{
    std::array<char, 256> buf{};
    bool closed = false;
    bool done = false;
    asio::steady_timer timer(ioc);
    std::function<void()> read_more;
    read_more = [&] {
        socket.async_read_some(asio::buffer(buf), [&](beast::error_code ec, std::size_t) {
            if (ec) {
                closed = ec != asio::error::operation_aborted;
                done = true;
                timer.cancel();
                return;
            }
            read_more(); // the server may answer before it closes
        });
    };
    read_more();
    timer.expires_after(timeout);
    timer.async_wait([&](beast::error_code ec) {
        if (!ec && !done) {
            socket.cancel();
        }
    });
    ioc.restart();
    ioc.run();
    return closed;
}

} // namespace clicker::fault
