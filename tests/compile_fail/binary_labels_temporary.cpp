// cairn::binary_labels of a temporary: BinaryLabels keeps a reference to the labels, which would dangle once the
// temporary is gone (AddressSanitizer: stack-use-after-scope), so the rvalue overload is deleted.
// EXPECT: deleted function
#include <cairn/roc/area.hpp>
#include <cairn/roc/input.hpp>

#include <string>
#include <vector>

int main() {
  const std::vector<double> scores{0.9, 0.2, 0.7, 0.4};
#ifdef CAIRN_COMPILE_FAIL_FIXED  // named labels outlive the BinaryLabels that refers to them
  const std::vector<std::string> names{"obstacle", "ground", "obstacle", "ground"};
  const auto labels = cairn::binary_labels(names, std::string("obstacle"));
#else
  const auto labels = cairn::binary_labels(std::vector<std::string>{"obstacle", "ground", "obstacle", "ground"},
                                           std::string("obstacle"));
#endif
  return cairn::auc(scores, labels) > 0.5 ? 0 : 1;
}
