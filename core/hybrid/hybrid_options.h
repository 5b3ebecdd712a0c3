#pragma once

#include <string>

namespace fm {

// What the front-Delaunay hybrid (seed 002) aims for and how long it may take.
struct HybridOptions {
  // A triangle is too large when its area exceeds this many times the equilateral triangle's of
  // its corners' mean size, sqrt(3)/4 s^2.
  double areaFactor = 2.6;     // about the front's triangle count on the samples
  int insertionsPerRound = 2;  // centroid passes per round (seed 002: twice)
  int sweepsPerRound = 3;      // Laplace sweeps of positions and sizes per round
  // Converged: a round that inserts nothing and whose last sweep moves no node by more than this
  // fraction of its size, nor changes a size by more than this fraction.
  double tolerance = 0.01;
  // Plain Laplace smoothing flattens a strongly graded mesh, whose small triangles then ask for
  // centroids again, round after round (a few a round, for ever, on the stress suite's graded
  // boundaries). After relaxedAfter rounds, each round's smoothing steps are scaled by
  // relaxation^(round - relaxedAfter).
  int relaxedAfter = 15;
  double relaxation = 0.8;
  // A run that has not converged by then stops with an error. The samples take 10 to 33 rounds;
  // on the stress suite's graded wedges the last centroids go in one a round along the narrowing
  // end, long after the nodes have settled: up to 103 rounds (3,000 graded and scaled domains,
  // median 10, 99th percentile 95).
  int maxRounds = 200;
};

// Empty when the options make sense; otherwise what is wrong with them, naming the field as the
// project file does.
std::string hybridOptionsProblem(const HybridOptions& options);

}  // namespace fm
