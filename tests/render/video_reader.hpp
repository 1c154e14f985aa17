// Reads an MP4 back for the tests and the benchmark, with FFmpeg's demuxer and H.264 decoder
// (libavformat, libavcodec): an independent reader of what VideoEncoder wrote (x264 encodes,
// FFmpeg's own h264 decoder decodes). Frames come out as RGBA8, converted with the colour
// matrix and range the stream is tagged with, so a wrong tag shows as wrong colours.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pera/render/image.hpp"

namespace pera::render::testing {

class VideoReader {
 public:
  explicit VideoReader(const std::string& path) {
    if (avformat_open_input(&format_, path.c_str(), nullptr, nullptr) < 0) {
      throw std::runtime_error("cannot open " + path);
    }
    if (avformat_find_stream_info(format_, nullptr) < 0) {
      throw std::runtime_error("no stream info in " + path);
    }
    stream_index_ = av_find_best_stream(format_, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream_index_ < 0) throw std::runtime_error("no video stream in " + path);
    stream_ = format_->streams[stream_index_];
    const AVCodec* decoder = avcodec_find_decoder(stream_->codecpar->codec_id);
    if (!decoder) throw std::runtime_error("no decoder for " + path);
    codec_ = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec_, stream_->codecpar);
    if (avcodec_open2(codec_, decoder, nullptr) < 0) {
      throw std::runtime_error("cannot open the decoder");
    }
    packet_ = av_packet_alloc();
    frame_ = av_frame_alloc();
  }
  ~VideoReader() {
    sws_freeContext(scale_);
    av_frame_free(&frame_);
    av_packet_free(&packet_);
    avcodec_free_context(&codec_);
    avformat_close_input(&format_);
  }
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  std::string format_name() const { return format_->iformat->name; }
  std::string codec_name() const { return avcodec_get_name(stream_->codecpar->codec_id); }
  std::string pixel_format() const {
    const char* n = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream_->codecpar->format));
    return n ? n : "";
  }
  int width() const { return stream_->codecpar->width; }
  int height() const { return stream_->codecpar->height; }
  double fps() const { return av_q2d(stream_->avg_frame_rate); }
  /// The frame count the container states (the MP4's sample table).
  long stated_frames() const { return static_cast<long>(stream_->nb_frames); }
  AVColorSpace colour_space() const { return stream_->codecpar->color_space; }
  AVColorRange colour_range() const { return stream_->codecpar->color_range; }

  /// Decodes the next frame into `rgba` and its presentation time [s]; false at the end.
  bool next(Image& rgba, double& time_s) {
    for (;;) {
      const int r = avcodec_receive_frame(codec_, frame_);
      if (r == 0) {
        to_rgba(rgba);
        time_s = static_cast<double>(frame_->best_effort_timestamp) * av_q2d(stream_->time_base);
        return true;
      }
      if (r == AVERROR_EOF) return false;
      if (r != AVERROR(EAGAIN)) throw std::runtime_error("decoding failed");
      if (flushing_) return false;
      // Feed the decoder the next packet of the stream, or the end.
      for (;;) {
        if (av_read_frame(format_, packet_) < 0) {
          flushing_ = true;
          avcodec_send_packet(codec_, nullptr);
          break;
        }
        const bool ours = packet_->stream_index == stream_index_;
        if (ours && avcodec_send_packet(codec_, packet_) < 0) {
          av_packet_unref(packet_);
          throw std::runtime_error("a packet the decoder refuses");
        }
        av_packet_unref(packet_);
        if (ours) break;
      }
    }
  }

 private:
  void to_rgba(Image& out) {
    const int w = frame_->width, h = frame_->height;
    scale_ = sws_getCachedContext(scale_, w, h, static_cast<AVPixelFormat>(frame_->format), w, h,
                                  AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!scale_) throw std::runtime_error("cannot convert the decoded frame");
    // The matrix and range the stream says it has; unspecified is taken as BT.601 limited,
    // FFmpeg's default.
    const int matrix = frame_->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
    const int full = frame_->color_range == AVCOL_RANGE_JPEG ? 1 : 0;
    sws_setColorspaceDetails(scale_, sws_getCoefficients(matrix), full,
                             sws_getCoefficients(SWS_CS_DEFAULT), 1, 0, 1 << 16, 1 << 16);
    out = Image(w, h);
    std::uint8_t* planes[1] = {out.rgba.data()};
    const int strides[1] = {4 * w};
    sws_scale(scale_, frame_->data, frame_->linesize, 0, h, planes, strides);
  }

  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* frame_ = nullptr;
  SwsContext* scale_ = nullptr;
  int stream_index_ = -1;
  bool flushing_ = false;
};

/// Peak signal-to-noise ratio of b against a over the RGB channels [dB]: 10 log10(255^2 / MSE).
inline double psnr_db(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr: sizes differ");
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - static_cast<double>(b.rgba[i + c]);
      sum += d * d;
      ++n;
    }
  }
  const double mse = sum / static_cast<double>(n);
  return mse == 0.0 ? 1e9 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace pera::render::testing
