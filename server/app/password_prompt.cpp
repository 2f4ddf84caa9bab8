#include "server/app/password_prompt.hpp"

#include "server/auth/password_hash.hpp"

#include <termios.h>
#include <unistd.h>

#include <iostream>

namespace clicker::app {

namespace {

// One line from stdin; on a terminal with echo switched off meanwhile.
std::optional<std::string> read_secret_line(const char* prompt, bool terminal)
{
    termios saved{};
    if (terminal) {
        std::cerr << prompt << std::flush;
        tcgetattr(STDIN_FILENO, &saved);
        termios quiet = saved;
        quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
        tcsetattr(STDIN_FILENO, TCSANOW, &quiet);
    }
    std::string line;
    const bool ok = static_cast<bool>(std::getline(std::cin, line));
    if (terminal) {
        tcsetattr(STDIN_FILENO, TCSANOW, &saved);
        std::cerr << "\n";
    }
    if (!ok) {
        return std::nullopt;
    }
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return line;
}

} // namespace

std::optional<std::string> read_password(const char* who, bool confirm)
{
    const bool terminal = isatty(STDIN_FILENO) != 0;
    auto first = read_secret_line("Password: ", terminal);
    if (!first) {
        std::cerr << who << ": no password given\n";
        return std::nullopt;
    }
    if (terminal && confirm) {
        const auto again = read_secret_line("Password again: ", terminal);
        if (!again || *again != *first) {
            std::cerr << who << ": the two passwords differ\n";
            return std::nullopt;
        }
    }
    if (first->size() < auth::minimum_password_length || first->size() > auth::maximum_password_length) {
        std::cerr << who << ": the password must have " << auth::minimum_password_length << " to "
                  << auth::maximum_password_length << " characters\n";
        return std::nullopt;
    }
    return first;
}

} // namespace clicker::app
