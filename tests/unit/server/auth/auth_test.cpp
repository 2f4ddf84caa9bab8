#include "server/auth/password_hash.hpp"
#include "server/auth/random_token.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/auth/sign_in_limiter.hpp"
#include "server/auth/sign_in_sessions.hpp"
#include "server/researcher/request_auth.hpp"

#include "unit/server/researcher/researcher_db.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using namespace std::chrono_literals;

TEST(PasswordHash, Argon2idVerifiesOnlyTheRightPassword)
{
    const std::string hash = auth::hash_password("correct horse battery");
    EXPECT_EQ(hash.rfind("$argon2id$", 0), 0u) << hash;
    EXPECT_TRUE(auth::verify_password("correct horse battery", hash));
    EXPECT_FALSE(auth::verify_password("correct horse batterz", hash));
    EXPECT_FALSE(auth::verify_password("", hash));
    EXPECT_FALSE(auth::verify_password("correct horse battery", "not a hash"));
    // A fresh salt each time.
    EXPECT_NE(auth::hash_password("correct horse battery"), hash);
}

TEST(Tokens, RandomDistinctHexAndDigestIsStable)
{
    const auto a = auth::random_token();
    const auto b = auth::random_token();
    EXPECT_EQ(a.size(), 64u);
    EXPECT_NE(a, b);
    EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(auth::token_digest(a), auth::token_digest(a));
    EXPECT_NE(auth::token_digest(a), auth::token_digest(b));
    EXPECT_NE(auth::token_digest(a), a);
    EXPECT_TRUE(auth::constant_time_equal(a, a));
    EXPECT_FALSE(auth::constant_time_equal(a, b));
    EXPECT_FALSE(auth::constant_time_equal(a, a.substr(1)));
}

TEST(SignInSessions, IssueFindExpireEnd)
{
    auth::SignInSessions sessions;
    const auto issued = sessions.issue("alice", 1000);
    const auto found = sessions.find(issued.token, 2000);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->researcher, "alice");
    EXPECT_EQ(found->csrf_token, issued.session.csrf_token);
    EXPECT_NE(found->csrf_token, issued.token);
    EXPECT_FALSE(sessions.find("", 2000));
    EXPECT_FALSE(sessions.find(auth::random_token(), 2000));
    EXPECT_FALSE(sessions.find(issued.token, 1000 + auth::SignInSessions::lifetime_us));
    EXPECT_TRUE(sessions.end(issued.token));
    EXPECT_FALSE(sessions.find(issued.token, 2000));
}

TEST(SignInLimiter, ThreePerMinutePerNameAndAddress)
{
    auth::SignInLimiter limiter;
    const auto t0 = auth::SignInLimiter::Clock::time_point{} + 1h;
    EXPECT_TRUE(limiter.allow("alice", "10.0.0.1", t0));
    EXPECT_TRUE(limiter.allow("alice", "10.0.0.1", t0 + 1s));
    EXPECT_TRUE(limiter.allow("alice", "10.0.0.1", t0 + 2s));
    EXPECT_FALSE(limiter.allow("alice", "10.0.0.1", t0 + 3s));
    // Another address or another name has its own budget.
    EXPECT_TRUE(limiter.allow("alice", "10.0.0.2", t0 + 3s));
    EXPECT_TRUE(limiter.allow("bob", "10.0.0.1", t0 + 3s));
    // A minute after the first attempt, one slot frees.
    EXPECT_FALSE(limiter.allow("alice", "10.0.0.1", t0 + 59s));
    EXPECT_TRUE(limiter.allow("alice", "10.0.0.1", t0 + 60s));
    EXPECT_FALSE(limiter.allow("alice", "10.0.0.1", t0 + 60s));
}

TEST(ResearcherAccounts, NamesAccountsSessionsAndAttempts)
{
    EXPECT_TRUE(auth::valid_researcher_name("alice.b-c_9"));
    EXPECT_FALSE(auth::valid_researcher_name(""));
    EXPECT_FALSE(auth::valid_researcher_name("a b"));
    EXPECT_FALSE(auth::valid_researcher_name("a\nb"));
    EXPECT_FALSE(auth::valid_researcher_name(std::string(65, 'a')));

    const auto dir = clicker::testing::fresh_temp_dir("auth");
    auto db = clicker::testing::researcher_db(dir / "db.sqlite");
    auth::add_researcher(*db, "alice", "$argon2id$fake", 5);
    EXPECT_THROW(auth::add_researcher(*db, "alice", "$argon2id$other", 6), std::runtime_error);
    EXPECT_EQ(auth::password_hash_of(*db, "alice"), "$argon2id$fake");
    EXPECT_FALSE(auth::password_hash_of(*db, "bob"));

    auth::SignInSessions sessions;
    const auto a = sessions.issue("alice", 100);
    const auto b = sessions.issue("alice", 200);
    auth::store_session(*db, a.session);
    auth::store_session(*db, b.session);
    auth::end_session(*db, b.session.token_hash, 300);
    const auto active = auth::active_sessions(*db, 400);
    ASSERT_EQ(active.size(), 1u);
    EXPECT_EQ(active[0].token_hash, a.session.token_hash);
    EXPECT_EQ(active[0].csrf_token, a.session.csrf_token);
    EXPECT_TRUE(auth::active_sessions(*db, a.session.expires_us).empty());
    // The database never holds the cookie token itself.
    SQLite::Statement q(*db, "SELECT COUNT(*) FROM researcher_sessions WHERE token_hash = ? OR csrf_token = ?");
    q.bind(1, a.token);
    q.bind(2, a.token);
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(0).getInt(), 0);

    auth::record_sign_in(*db, "mallory", "10.0.0.9", auth::SignInOutcome::unknown_user, 500);
    auth::record_sign_in(*db, "alice", "10.0.0.9", auth::SignInOutcome::rate_limited, 501);
    SQLite::Statement log(*db, "SELECT researcher, outcome FROM researcher_sign_ins ORDER BY attempt_id");
    ASSERT_TRUE(log.executeStep());
    EXPECT_EQ(log.getColumn(1).getString(), "unknown_user");
    ASSERT_TRUE(log.executeStep());
    EXPECT_EQ(log.getColumn(1).getString(), "rate_limited");
}

TEST(RequestAuth, CookieCsrfOriginAndAddress)
{
    auth::SignInSessions sessions;
    const auto issued = sessions.issue("alice", researcher::now_us());
    web::Request req{boost::beast::http::verb::post, "/api/researcher/sign-out", 11};
    req.set(boost::beast::http::field::host, "example.org");
    EXPECT_FALSE(researcher::signed_in(sessions, req));
    req.set(boost::beast::http::field::cookie, "other=1; clicker_researcher=" + issued.token);
    ASSERT_TRUE(researcher::signed_in(sessions, req));
    EXPECT_FALSE(researcher::csrf_matches(req, issued.session));
    req.set(researcher::csrf_header, "wrong");
    EXPECT_FALSE(researcher::csrf_matches(req, issued.session));
    req.set(researcher::csrf_header, issued.session.csrf_token);
    EXPECT_TRUE(researcher::csrf_matches(req, issued.session));

    EXPECT_TRUE(researcher::same_origin(req));
    req.set(boost::beast::http::field::origin, "https://example.org");
    EXPECT_TRUE(researcher::same_origin(req));
    req.set(boost::beast::http::field::origin, "https://evil.example");
    EXPECT_FALSE(researcher::same_origin(req));

    // The connection resolves the client (http/client_address, its own
    // tests); a forwarded header never reaches the limits itself.
    req.set("X-Clicker-Peer", "10.1.2.3");
    req.set("X-Forwarded-For", "6.6.6.6");
    EXPECT_EQ(researcher::client_address(req), "10.1.2.3");

    const auto cookie = researcher::session_set_cookie("tok", false);
    EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
    EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos);
    EXPECT_EQ(cookie.find("Secure"), std::string::npos);
    EXPECT_NE(researcher::session_set_cookie("tok", true).find("; Secure"), std::string::npos);
}
