// The one JSON dialect of a rendered frame: its options, totals and per-tile records, the counts
// written from SweepCounts' one field list.
#pragma once

#include <nlohmann/json.hpp>

#include "reports/lib/metrics.hpp"
#include "zsweep/render/frame.hpp"
#include "zsweep/render/render_options.hpp"

namespace zs::reports {

nlohmann::json options_json(const RenderOptions& o);
nlohmann::json frame_totals_json(const FrameStats& s);
nlohmann::json tiles_json(const std::vector<TileRecord>& tiles);
// The inverse of tiles_json: every field it writes, read back (peak_list_bytes_added, which it
// does not write, stays 0). Throws nlohmann::json's exceptions for a missing or mistyped key.
std::vector<TileRecord> tiles_from_json(const nlohmann::json& tiles);
// The "frame" record's results: totals, the tile records (unless left out) and, when given, the
// error against a reference. Every frame a record holds is in this one dialect.
nlohmann::json frame_results(const Frame& frame, const ImageError* error = nullptr, bool with_tiles = true);

}  // namespace zs::reports
