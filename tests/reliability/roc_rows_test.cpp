// Rows of docs/reliability.md for the ROC functions: each TEST_CASE is named by its row id and asserts the outcome
// the table documents (cmake/check_reliability.cmake checks that rows and tests match).
#include <cairn/roc.hpp>

#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;

TEST_CASE("lib.roc.auc.empty: auc of no scores throws invalid_input", "[reliability][roc]") {
  CHECK(invalid_input_message([] { (void)cairn::auc(std::vector<double>{}, std::vector<int>{}); }) ==
        "cairn::auc: scores: must not be empty");
}

TEST_CASE("lib.roc.auc.size_mismatch: auc with fewer labels than scores throws invalid_input", "[reliability][roc]") {
  CHECK(invalid_input_message([] {
          (void)cairn::auc(std::vector<double>{0.1, 0.2, 0.3, 0.4}, std::vector<int>{0, 1});
        }) == "cairn::auc: labels.size() = 2: must equal scores.size() = 4");
}
