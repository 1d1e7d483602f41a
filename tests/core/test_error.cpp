// The error types of the public boundary (each the CLI's exit code: InvalidInput 2, PoseError 3,
// ToolError its own) and the text of every pose status, as the CSV files and messages spell it.
#include <gtest/gtest.h>

#include <string>

#include "pkm/core/error.hpp"

using namespace pkm;

TEST(PoseStatusText, EveryStatusAsTheFilesSpellIt) {
  EXPECT_STREQ(to_string(PoseStatus::ok), "ok");
  EXPECT_STREQ(to_string(PoseStatus::unreachable), "unreachable");
  EXPECT_STREQ(to_string(PoseStatus::singular), "singular");
  EXPECT_STREQ(to_string(PoseStatus::ill_conditioned), "ill-conditioned");
  EXPECT_STREQ(to_string(PoseStatus::limit), "limit");
  // the numeric values are the status codes of the map files (docs/cli.md)
  EXPECT_EQ(static_cast<int>(PoseStatus::ok), 0);
  EXPECT_EQ(static_cast<int>(PoseStatus::unreachable), 1);
  EXPECT_EQ(static_cast<int>(PoseStatus::singular), 2);
  EXPECT_EQ(static_cast<int>(PoseStatus::ill_conditioned), 3);
  EXPECT_EQ(static_cast<int>(PoseStatus::limit), 4);
  EXPECT_STREQ(to_string(static_cast<PoseStatus>(17)), "unknown");
}

TEST(Errors, RequireThrowsInvalidInputWithTheMessage) {
  EXPECT_NO_THROW(require(true, "never"));
  try {
    require(false, "--wrench: 5 values, 6 expected");
    ADD_FAILURE() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "--wrench: 5 values, 6 expected");
  }
}

TEST(Errors, PoseAndToolErrorsCarryTheirCodes) {
  const PoseError p(PoseStatus::limit, "joint B1 outside its limits");
  EXPECT_EQ(p.status(), PoseStatus::limit);
  EXPECT_EQ(std::string(p.what()), "joint B1 outside its limits");
  const ToolError t(2, "ccx not found");
  EXPECT_EQ(t.exit_code(), 2);
  EXPECT_EQ(std::string(t.what()), "ccx not found");
}
