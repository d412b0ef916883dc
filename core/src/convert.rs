//! Converting faces between schemes by resampling component curves (in progress).
