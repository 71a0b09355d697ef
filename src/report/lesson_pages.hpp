#pragma once
// The pages lessons show (page shots, card pictures): a map file's page as `stickslip map`
// draws it, or one page of a report file as `stickslip report` draws it.
#include <map>
#include <memory>
#include <string>

#include "lesson/lesson_sources.hpp"

namespace stickslip::report {

/// A lesson::LessonSources::PageFn. Each map file and each report file is read and run once,
/// however many of its pages the lesson shows and at however many sizes they are drawn; a
/// report's maps run only for a map or claims page. A report page's number is the one the
/// report gives it ("page 4 of 14"), its maps run or not. Refuses (InputError
/// naming the lesson, the JSON path and the file) a missing or bad file, or a page the report
/// does not have, with a did-you-mean.
class LessonPages {
public:
    void operator()(render::Canvas& canvas, const lesson::Lesson& lesson, const lesson::PageRef& ref,
                    const run::Options& options);

    struct LoadedReport;  ///< a report file read and its scenarios run
    struct LoadedMap;     ///< a map file read and run

private:
    // Shared: a std::function copies its target.
    std::shared_ptr<std::map<std::string, std::shared_ptr<LoadedReport>>> reports_ =
        std::make_shared<std::map<std::string, std::shared_ptr<LoadedReport>>>();
    std::shared_ptr<std::map<std::string, std::shared_ptr<LoadedMap>>> maps_ =
        std::make_shared<std::map<std::string, std::shared_ptr<LoadedMap>>>();
};

}  // namespace stickslip::report
