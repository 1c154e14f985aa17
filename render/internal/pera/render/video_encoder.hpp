// An MP4 file of H.264 video through FFmpeg's libraries (libavcodec, libavformat, libswscale),
// encoded frame by frame as the frames are rendered: RGBA8 pictures in, converted to yuv420p
// (BT.709, limited range) and encoded with libx264 (preset veryfast), muxed into MP4. The file
// is written under a temporary name next to its target (common::TempFile: exclusive, never through
// a symlink) and renamed onto it by finish(); an encoder destroyed before finish() removes it.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "pera/render/image.hpp"

namespace pera::render {

/// The video could not be encoded or written (no H.264 encoder, a full disk); what() is one
/// line.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// x264's constant rate factor (lower is better and larger; 23 is x264's default): at 20 the
/// decoded frames of a 320x180 run are 35.7-37.7 dB PSNR from the pictures drawn (thin
/// anti-aliased lines and text; tests/render/video_test.cpp), and the paper run's 901 frames of
/// 1280x720 take 1.17 MB (docs/rendering.md, "Videos").
inline constexpr int kVideoCrf = 20;

class VideoEncoder {
 public:
  /// Opens the encoder and the file for frames of width x height (both even) at `fps` frames a
  /// second (in [0.01, 1000], video_request.hpp). Throws VideoError, or common::OutputError when
  /// the temporary file cannot be created.
  VideoEncoder(const std::filesystem::path& target, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes the next frame (width x height, like the encoder). Throws VideoError.
  void add(const Image& frame);
  /// Flushes the encoder, completes the MP4 and renames it onto the target. Throws VideoError.
  void finish();

  /// The libavcodec encoder in use ("libx264", or another H.264 encoder without it).
  const std::string& encoder_name() const;
  long frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pera::render
