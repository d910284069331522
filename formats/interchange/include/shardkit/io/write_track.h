// Writes a simulation's Track as plain tables: CSV, or JSON lines when the path ends
// in .jsonl (any case). One row per frame and piece (or particle), frame-major, in the
// Track's order. Numbers are printed in the shortest form that parses back to the same
// double, so the files carry the exact values and identical tracks give identical bytes.
// Written whole or not at all; "-" writes CSV to standard output.
#pragma once

#include <string>

#include "shardkit/io/output_set.h"
#include "shardkit/result.h"
#include "shardkit/track.h"

namespace shardkit::io {

// CSV header: frame,time,node,tx,ty,tz,qx,qy,qz,qw
// JSON lines: {"frame":0,"time":0,"node":"part_000","tx":...,"qw":1}
// Rotations are written as the Track holds them (not renormalised).
Status write_piece_track(const Track& track, const std::string& path);

// CSV header: frame,time,group,id,px,py,pz,vx,vy,vz,age
// JSON lines: {"frame":0,"time":0,"group":"dust","id":7,"px":...,"age":0.5}
Status write_particle_track(const Track& track, const std::string& path);

// The same as files of a set: nothing reaches `path` before outputs.commit().
Status write_piece_track(const Track& track, const std::string& path, OutputSet& outputs);
Status write_particle_track(const Track& track, const std::string& path, OutputSet& outputs);

// The text the writers above produce, for callers that want it in memory.
enum class TrackFormat { Csv, JsonLines };
Result<std::string> format_piece_track(const Track& track, TrackFormat format);
Result<std::string> format_particle_track(const Track& track, TrackFormat format);

}  // namespace shardkit::io
