#pragma once

// Save As into another folder: files the course names relative to its old folder (meshes, the OctoMap)
// are renamed relative to the new one, so they keep naming the same files.

#include "slalom/scene/document.hpp"

#include <filesystem>
#include <string>

namespace slalom::scene {

// `file` (relative to `from_dir`) relative to `to_dir`; an absolute `file` is returned as it is, and so is
// a file that has no relative name from `to_dir` (another drive). Both folders are absolute.
std::string rebased_path(const std::string& file, const std::filesystem::path& from_dir,
                         const std::filesystem::path& to_dir);

// Renames the course's relative files from `from_dir` to `to_dir` as one undoable step named `step_name`.
// True: a step was pushed (undo it when the save fails); false: no file name changed.
bool rebase_relative_paths(CourseDocument& document, const std::filesystem::path& from_dir,
                           const std::filesystem::path& to_dir, const std::string& step_name);

}  // namespace slalom::scene
