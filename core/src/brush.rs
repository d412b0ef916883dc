//! Variable-width brush outlines shared by styles (in progress).
