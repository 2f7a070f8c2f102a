// Where finished frames go: PNG files (encoded on a worker thread while the
// next frame draws) and, optionally, an MP4 through ffmpeg (raw RGB frames
// piped in). Both are written under temporary names and renamed when complete.
#pragma once

#include "render/image.hpp"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace tensegrity::render {

// Path of ffmpeg (TENSEGRITY_FFMPEG, else the first on PATH), or "" if none.
std::string find_ffmpeg();

struct VideoSettings {
  std::string path;  // "" for none
  double fps = 25.0;
  int crf = 18;      // x264 quality (lower is better)
};

class FrameSink {
 public:
  // frames_dir must exist. Throws std::runtime_error if ffmpeg cannot start.
  FrameSink(std::string frames_dir, const PngOptions& png, const VideoSettings& video, int width, int height);
  ~FrameSink();  // abandons unfinished output (temporary files removed)
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Queues frame `index` (frame_%06d.png); blocks while two frames are waiting.
  // Rethrows a failure of the worker.
  void push(int index, Image&& image);
  // Waits for every frame, closes the video and renames it into place.
  void finish();
  static std::string frame_name(int index);

 private:
  void work();
  void fail_if_worker_failed();

  std::string dir_;
  PngOptions png_;
  VideoSettings video_;
  std::string video_tmp_;
  int width_, height_;
  FILE* ffmpeg_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, Image>> queue_;
  bool closing_ = false, finished_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace tensegrity::render
