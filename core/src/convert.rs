//! Converting faces between schemes by resampling component curves (in progress).

/// Placeholder until scheme conversion lands.
pub fn convert(shape: &crate::Shape, from: &crate::Scheme, to: &crate::Scheme) -> crate::Result<crate::Shape> {
    if from.name == to.name {
        return Ok(shape.clone());
    }
    Err(crate::Error::invalid(format!("cannot convert {} to {} yet", from.name, to.name), ""))
}
