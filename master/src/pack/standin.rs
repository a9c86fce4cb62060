//! TEMPORARY stand-in until the Casting model's variable table lands; replaced by
//! `<casting::CastingModel as Fmi2Model>::model_info`.

use std::sync::OnceLock;

use castfmu_fmi2::variables::ModelInfo;

pub fn casting_model_info() -> &'static ModelInfo {
    static INFO: OnceLock<ModelInfo> = OnceLock::new();
    INFO.get_or_init(|| ModelInfo {
        model_name: "Casting".into(),
        model_identifier: "Casting".into(),
        description: "stand-in".into(),
        version: "0.1.0".into(),
        units: vec![],
        log_categories: vec![],
        default_experiment: None,
        variables: vec![],
    })
}
