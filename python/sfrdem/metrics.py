"""The headline numbers of one case, as `sfrdem sweep` puts them in campaign.json's `metrics`.

campaign.json is written only when every case has ended; these are the same numbers taken from a
finished case's own manifest at any time, chosen exactly as workflow/campaign/campaign_results.cpp
chooses them (a number that is missing or was not measured is None):

* silo: `width2_slope`, `width2_intercept` (`dem`, `dem_uncertainty`, `sfr`, `theory`), `heights[]`,
  `gaussian_variance_at` (keyed by height, "10"), `flow_rate` (`rate`, `uncertainty`);
* couette: `fitted_quantity`, `fit_window`, `half_width_dem` (+ uncertainty keys), `half_width_sfr`,
  `half_width.linear` / `.angular`, `near_wall_velocity`, `transient`, `log_shape_error`,
  `flat_stretch`, `cell`;
* any other scene (box): its `results` as they are;
* every scene: `packing` and `cost`.
"""

from __future__ import annotations

from typing import Any

COST_KEYS = ("particle_steps", "wall_seconds", "cpu_seconds", "particle_steps_per_second", "bytes_per_particle", "threads")


def case_metrics(scenario: str, manifest: dict[str, Any]) -> dict[str, Any]:
    """The `metrics` campaign.json gives a finished case of scene `scenario` with this manifest."""
    results = manifest.get("results") or {}
    if scenario == "couette" and "comparison" in results:
        metrics = _couette(results, manifest.get("inputs") or {})
    elif scenario == "silo" and "comparison" in results:
        metrics = _silo(results)
    else:
        metrics = dict(results)
    metrics["packing"] = results.get("packing")
    metrics["cost"] = {key: at(results, "cost", key) for key in COST_KEYS}
    return metrics


def at(value: Any, *keys: str) -> Any:
    """value[k1][k2]..., or None where a key is missing (a JSON pointer that may not resolve)."""
    for key in keys:
        if not isinstance(value, dict) or key not in value:
            return None
        value = value[key]
    return value


def _silo(results: dict[str, Any]) -> dict[str, Any]:
    comparison = results["comparison"]
    metrics: dict[str, Any] = {
        line: {
            "dem": at(comparison, "dem", line),
            "dem_uncertainty": at(comparison, "dem", f"{line}_uncertainty"),
            "sfr": at(comparison, "sfr", line),
            "theory": at(comparison, "sfr", f"{line}_theory"),
        }
        for line in ("width2_slope", "width2_intercept")
    }
    heights = at(comparison, "heights") or []
    metrics["gaussian_variance_at"] = {
        _height_key(at(h, "z")): {
            "dem": at(h, "gaussian_variance_dem"),
            "dem_uncertainty": at(h, "gaussian_variance_dem_uncertainty"),
            "sfr": at(h, "gaussian_variance_sfr"),
        }
        for h in heights
    }
    keys = ("z", "width2_dem", "width2_dem_uncertainty", "width2_sfr", "gaussian_variance_dem",
            "gaussian_variance_dem_uncertainty", "gaussian_variance_sfr", "profile_error")
    metrics["heights"] = [{key: at(h, key) for key in keys} for h in heights]
    metrics["flow_rate"] = {
        "rate": at(results, "silo", "flow_rate", "rate"),
        "uncertainty": at(results, "silo", "flow_rate", "uncertainty"),
    }
    return metrics


def _height_key(z: Any) -> str:
    """A height as campaign.json names it: C's %g of the number ("10", "2.5"), "nan" without one."""
    return format(float("nan") if z is None else float(z), "g")


def _couette(results: dict[str, Any], inputs: dict[str, Any]) -> dict[str, Any]:
    c = results["comparison"]
    return {
        "fitted_quantity": at(c, "fitted_quantity"),
        "fit_window": at(c, "fit_window"),
        "half_width_dem": at(c, "half_width_dem"),
        "half_width_dem_uncertainty": at(c, "half_width_dem_uncertainty"),
        "half_width_dem_uncertainty_plateau": at(c, "half_width_dem_uncertainty_plateau"),
        "near_wall_velocity": {
            "dem": at(c, "dem", "near_wall_velocity", "value"),
            "dem_uncertainty": at(c, "dem", "near_wall_velocity", "uncertainty"),
        },
        "transient": at(results, "couette", "transient"),
        "half_width_sfr": at(c, "half_width_sfr"),
        "half_width": {
            quantity: {
                "dem": at(c, "dem", "half_width", quantity, "half_width"),
                "dem_uncertainty": at(c, "dem", "half_width", quantity, "uncertainty"),
                "sfr_H1": at(c, "sfr", "half_width", quantity, "H1"),
                "sfr_H2": at(c, "sfr", "half_width", quantity, "H2"),
                "sfr_raw": at(c, "sfr", "half_width", quantity, "raw"),
            }
            for quantity in ("linear", "angular")
        },
        "log_shape_error": at(c, "log_shape_error"),
        "flat_stretch": {
            "dem": at(c, "dem", "flat_stretch"),
            "H1": at(c, "sfr", "flat_stretch", "H1"),
            "H2": at(c, "sfr", "flat_stretch", "H2"),
        },
        "cell": {
            "inner_radius": at(inputs, "geometry", "inner_radius"),
            "outer_radius": at(inputs, "geometry", "outer_radius"),
            "angular_velocity": at(inputs, "shear", "angular_velocity"),
            "mu": at(inputs, "contact", "mu"),
            "wedge_angle": at(inputs, "geometry", "wedge_angle"),
            "mobile": at(results, "couette", "mobile"),
            "driven": at(results, "couette", "driven"),
            "frozen": at(results, "couette", "frozen"),
        },
    }
