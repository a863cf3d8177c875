//! Parameter studies on top of the analyses: the paper's study as data ([`paper`]), sweeps of
//! any analysis over a grid of typed parameters ([`sweep`]), one model's stability report and
//! its nonlinear critical speed, and figures as data.

pub mod critical_speed;
pub mod figure;
pub mod paper;
pub mod stability_report;
pub mod sweep;
