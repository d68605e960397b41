"""The monitor: a virtual chain-tension sensor for a running face.

Sources (:mod:`.opcua`, :mod:`.replay`) stream the drive signals a face measures as
:class:`~afc_studio.monitor.frames.Frame` items; :mod:`.estimator` runs the project's model in
lockstep with them, corrected by an ensemble Kalman filter, and gives the tension of every
volume with its uncertainty; :mod:`.alarms` raises and clears alarms; :mod:`.recording` writes
measured and estimated signals to a result store that opens as a run. :mod:`.server` publishes
a recorded run as a face's controller would (tests, demonstrations).
"""
