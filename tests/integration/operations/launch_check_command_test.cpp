// `clicker check --launch` as a researcher runs it: the shipped default
// study passes `clicker check` but is not ready to launch (its placeholders
// and sample codes, issue 14), and the command prints what to enter in
// Prolific either way.
#include "server_process.hpp"

#include <gtest/gtest.h>

using clicker::testing::run_clicker;

namespace {

const std::string need_for_speed = std::string(CLICKER_SOURCE_DIR) + "/studies/need-for-speed";

} // namespace

TEST(CheckLaunch, TheShippedTemplateChecksButIsNotReadyToLaunch)
{
    const auto plain = run_clicker({"check", need_for_speed});
    EXPECT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_NE(plain.output.find("\nok\n"), std::string::npos) << plain.output;

    const auto launch = run_clicker({"check", "--launch", need_for_speed, "--url", "https://studies.example.org/s/nfs/"});
    EXPECT_EQ(launch.exit_code, 1) << launch.output;
    for (const std::string line :
         {"not ready to launch (6 problems):\n", "  text/consent.md:21: placeholder text left in: \"[RESEARCHER: ",
          "  /outcomes/completed/code: \"C1NFSDONE\" is the sample code of the shipped study need-for-speed;",
          "    https://studies.example.org/s/nfs/?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}"
          "&SESSION_ID={{%SESSION_ID%}}\n",
          "    completed     C1NFSDONE  approve and pay\n", "\nnot ready to launch\n"}) {
        EXPECT_NE(launch.output.find(line), std::string::npos) << line << "\nin:\n" << launch.output;
    }
}

TEST(CheckLaunch, RefusesAnAddressThatIsNotHttps)
{
    const auto run = run_clicker({"check", "--launch", need_for_speed, "--url", "http://example.org/"});
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--url must be the participants' https:// address"), std::string::npos) << run.output;
}
