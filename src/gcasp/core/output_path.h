// Where a frame's files go inside a run's output folder. Frame names come
// from users' files (capture.json, detections), so they are mapped to a
// relative path that cannot leave the output folder or land on the run's
// own files, whatever the name holds.
#pragma once

#include <filesystem>
#include <string>

namespace gcasp {

// The folder of frame `frame_name` relative to the output folder. The name's
// '/'-separated parts become nested folders; in each part, every byte other
// than letters, digits and - _ . + , = @ is written as %XX (hex), and so is
// a leading '.', so that no part is "." or ".." or hidden (the run's locks
// and temporaries start with '.'); a part that equals one of the run's own
// file names (summary.json, index.html, report, objects, result.json, ...;
// any case) gets its first letter written as %XX; an empty part becomes "%".
// Different names always give different folders, and the same name the same.
std::filesystem::path FrameOutputPath(const std::string& frame_name);

// The part of a URL that names the relative path `path` ('/' kept, every
// other byte outside A-Z a-z 0-9 - _ . ~ written as %XX), for links in the
// report.
std::string UrlEncodePath(const std::string& path);

}  // namespace gcasp
