#include "pera/render/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <cstring>
#include <optional>

#include "pera/common/atomic_file.hpp"
#include "pera/scenario/video_request.hpp"

namespace pera::render {

namespace {

std::string av_text(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

// The H.264 encoders to try, best first: libx264 (Debian's libavcodec has it), then whatever
// other H.264 encoder this libavcodec has (a build without x264 may have openh264).
const AVCodec* find_h264_encoder() {
  if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
  return avcodec_find_encoder(AV_CODEC_ID_H264);
}

// libavformat 61 made the write callback's buffer const.
#if LIBAVFORMAT_VERSION_MAJOR >= 61
using WriteBuffer = const std::uint8_t*;
#else
using WriteBuffer = std::uint8_t*;
#endif

constexpr int kIoBufferBytes = 1 << 16;

}  // namespace

struct VideoEncoder::State {
  std::optional<common::TempFile> file;
  std::string io_error;  // the first write or seek failure, kept to be thrown after the call
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scale = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::string encoder;
  int width = 0, height = 0;
  long frames = 0;
  bool finished = false;

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scale);
    avcodec_free_context(&codec);
    if (io) {
      av_freep(&io->buffer);
      avio_context_free(&io);
    }
    avformat_free_context(format);  // does not touch the custom io (freed above)
  }

  // The muxer's output goes through the TempFile. No exception may cross FFmpeg's C code: a
  // failure is kept and reported as EIO, and thrown by check() after the call that met it.
  static int write(void* opaque, WriteBuffer buf, int size) {
    State& s = *static_cast<State*>(opaque);
    try {
      s.file->write(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(size));
      return size;
    } catch (const std::exception& e) {
      if (s.io_error.empty()) s.io_error = e.what();
      return AVERROR(EIO);
    }
  }
  static std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
    State& s = *static_cast<State*>(opaque);
    try {
      whence &= ~AVSEEK_FORCE;
      if (whence == AVSEEK_SIZE) {
        const std::int64_t here = s.file->seek(0, SEEK_CUR);
        const std::int64_t size = s.file->seek(0, SEEK_END);
        s.file->seek(here, SEEK_SET);
        return size;
      }
      return s.file->seek(offset, whence);
    } catch (const std::exception& e) {
      if (s.io_error.empty()) s.io_error = e.what();
      return AVERROR(EIO);
    }
  }

  [[noreturn]] void fail(const std::string& what, int err) {
    throw VideoError(io_error.empty() ? "video: " + what + ": " + av_text(err) : io_error);
  }
  void check(int err, const char* what) {
    if (err < 0) fail(what, err);
    if (!io_error.empty()) throw VideoError(io_error);
  }

  // Sends `f` (nullptr: the end) and writes every packet the encoder has ready.
  void encode(const AVFrame* f) {
    check(avcodec_send_frame(codec, f), "cannot encode a frame");
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "cannot encode a frame");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "cannot write the video");
    }
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& target, int width, int height, double fps)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    char size[64];
    std::snprintf(size, sizeof size, "%dx%d", width, height);
    throw VideoError(
        std::string("video: the frame size must be even and positive (yuv420p), not ") + size);
  }
  if (!(fps >= scenario::kMinVideoFps && fps <= scenario::kMaxVideoFps))
    throw VideoError(std::string("video: frames per second must be in ") +
                     scenario::kVideoFpsRange);
  s.width = width;
  s.height = height;
  // FFmpeg's own lines (x264's settings, the muxer's statistics) are not pera's output; its
  // errors come back through the return codes.
  av_log_set_level(AV_LOG_ERROR);
  const AVCodec* codec = find_h264_encoder();
  if (!codec) {
    throw VideoError(
        std::string("video: this FFmpeg (libavcodec ") + AV_STRINGIFY(LIBAVCODEC_VERSION) +
        ") has no H.264 encoder: install one built with libx264 (Debian: libavcodec59)");
  }
  s.encoder = codec->name;
  int r = avformat_alloc_output_context2(&s.format, nullptr, "mp4", nullptr);
  if (r < 0 || !s.format) s.fail("no MP4 muxer", r);
  s.file.emplace(target);
  auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBufferBytes));
  if (!buffer) throw VideoError("video: out of memory");
  s.io = avio_alloc_context(buffer, kIoBufferBytes, 1, &s, nullptr, &State::write, &State::seek);
  if (!s.io) {
    av_free(buffer);
    throw VideoError("video: out of memory");
  }
  s.format->pb = s.io;
  s.format->flags |= AVFMT_FLAG_CUSTOM_IO;

  s.codec = avcodec_alloc_context3(codec);
  if (!s.codec) throw VideoError("video: out of memory");
  const AVRational rate = av_d2q(fps, 1000000);
  s.codec->width = width;
  s.codec->height = height;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  s.codec->thread_count = 0;  // the encoder's choice: every core
  // The colours the conversion below produces, stated so that a player converts them back.
  s.codec->colorspace = AVCOL_SPC_BT709;
  s.codec->color_primaries = AVCOL_PRI_BT709;
  s.codec->color_trc = AVCOL_TRC_BT709;
  s.codec->color_range = AVCOL_RANGE_MPEG;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (s.encoder == "libx264") {
    // veryfast: x264's fast presets trade file size for speed, and the frames here are mostly
    // flat colour; the paper run's 901 frames of 1280x720 encode in 8.4 s on the shared
    // 2-core machine (render_bench, docs/rendering.md "Cost"), hidden behind the rendering.
    av_dict_set(&options, "preset", "veryfast", 0);
    av_dict_set(&options, "crf", std::to_string(kVideoCrf).c_str(), 0);
  }
  r = avcodec_open2(s.codec, codec, &options);
  av_dict_free(&options);
  if (r < 0) s.fail("cannot open the " + s.encoder + " encoder", r);

  s.stream = avformat_new_stream(s.format, nullptr);
  if (!s.stream) throw VideoError("video: out of memory");
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;
  s.check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "cannot set the stream");
  s.check(avformat_write_header(s.format, nullptr), "cannot write the MP4 header");

  s.scale = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!s.scale) throw VideoError("video: cannot convert RGBA to yuv420p (libswscale)");
  // Full-range RGB in, BT.709 limited-range YUV out, as tagged on the codec above.
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(s.scale, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.frame || !s.packet) throw VideoError("video: out of memory");
  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = width;
  s.frame->height = height;
  s.check(av_frame_get_buffer(s.frame, 0), "cannot allocate a frame");
}

VideoEncoder::~VideoEncoder() = default;  // the TempFile, never committed, is removed

void VideoEncoder::add(const Image& image) {
  State& s = *state_;
  if (s.finished) throw VideoError("video: a frame after the end");
  if (image.width != s.width || image.height != s.height ||
      image.rgba.size() != static_cast<std::size_t>(s.width) * s.height * 4) {
    throw VideoError("video: a frame of another size than the video's");
  }
  // The encoder may still hold the previous frame's buffer (x264's lookahead): a fresh one then.
  s.check(av_frame_make_writable(s.frame), "cannot allocate a frame");
  const std::uint8_t* planes[1] = {image.rgba.data()};
  const int strides[1] = {4 * s.width};
  sws_scale(s.scale, planes, strides, 0, s.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames;
  s.encode(s.frame);
  ++s.frames;
}

void VideoEncoder::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.encode(nullptr);
  s.check(av_write_trailer(s.format), "cannot complete the MP4");
  avio_flush(s.io);
  if (!s.io_error.empty()) throw VideoError(s.io_error);
  s.finished = true;
  try {
    s.file->commit();
  } catch (const std::exception& e) {
    throw VideoError(e.what());
  }
}

const std::string& VideoEncoder::encoder_name() const { return state_->encoder; }

long VideoEncoder::frames() const { return state_->frames; }

}  // namespace pera::render
