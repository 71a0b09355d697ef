#pragma once
// The pages lessons show (page shots, card pictures): a map file's page as `stickslip map`
// draws it, or one page of a report file as `stickslip report` draws it.
#include <map>
#include <memory>
#include <string>

#include "lesson/lesson_sources.hpp"

namespace stickslip::report {

/// A lesson::LessonSources::PageFn. Each report file is read and run once, however many of
/// its pages the lesson shows; its maps run only for a map or claims page. Refuses (InputError
/// naming the lesson, the JSON path and the file) a missing or bad file, or a page the report
/// does not have, with a did-you-mean.
class LessonPages {
public:
    void operator()(render::Canvas& canvas, const lesson::Lesson& lesson, const lesson::PageRef& ref,
                    const run::Options& options);

    struct LoadedReport;  ///< a report file read and its scenarios run

private:
    // Shared: a std::function copies its target.
    std::shared_ptr<std::map<std::string, std::shared_ptr<LoadedReport>>> reports_ =
        std::make_shared<std::map<std::string, std::shared_ptr<LoadedReport>>>();
};

}  // namespace stickslip::report
