#pragma once
// The two channels a study steps (cilium/study.hpp): the cilium channel and, beside it, the
// same channel without the cilium, the WSS/OSI reference. Built in place: a channel's
// coupling points into it, so neither is copied or moved.
#include <memory>

#include "cilium/channel.hpp"

namespace biofsi::cilium {

struct StudyChannels {
  StudyChannels(const PhysicalParameters& physical, const Resolution& resolution, bool with_reference)
      : channel(physical, resolution),
        reference(with_reference ? std::make_unique<CiliumChannel>(without_cilium(physical), resolution) : nullptr) {}
  StudyChannels(const StudyChannels&) = delete;
  StudyChannels& operator=(const StudyChannels&) = delete;

  static PhysicalParameters without_cilium(PhysicalParameters physical) {
    physical.with_cilium = false;
    return physical;
  }

  CiliumChannel channel;
  std::unique_ptr<CiliumChannel> reference;  // null: no reference
};

}  // namespace biofsi::cilium
