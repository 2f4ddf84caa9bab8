#pragma once
// One problem in a study: where (a JSON pointer into study.json such as
// "/phases/3/items/0/type") and what was expected.

#include <string>

namespace clicker::study {

struct StudyError {
    std::string path;
    std::string message;
};

} // namespace clicker::study
