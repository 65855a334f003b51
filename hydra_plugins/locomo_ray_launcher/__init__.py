"""Hydra launcher `hydra/launcher=ray`: each sweep job runs as a Ray task, on a local Ray
instance or on the cluster at `hydra.launcher.ray.init.address`.

locomo's own (not hydra-ray-launcher 1.2.2, whose cloudpickle<3 pin conflicts with joblib>=1.6
and which pulls in boto3 and ray[default] for its AWS mode); the config keys are the same
(`ray.init`, `ray.remote`), so commands written for that plugin work unchanged.
"""
