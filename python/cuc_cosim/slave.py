"""Slaves of the packed FMUs through fmpy's low-level FMU2Slave, with their log lines captured
(so a caller can show why a call was refused) and value lookup by name."""

import shutil
import tempfile
from ctypes import byref

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy


class Slave:
    """An fmpy FMU2Slave with a capturing logger and value lookup by name."""

    def __init__(self, fmu_path, unzip_dir, model_description, instance_name="instance", guid=None, logging_on=False):
        self.messages = []
        self.md = model_description
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.fmu = FMU2Slave(
            guid=guid or model_description.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )

        def log(env, name, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self._logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        addLoggerProxy(byref(self.callbacks))
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)

    def vr(self, name):
        return self.vars[name].valueReference

    def get(self, name):
        v = self.vars[name]
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type == "Integer":
            return self.fmu.getInteger([v.valueReference])[0]
        return self.fmu.getBoolean([v.valueReference])[0]

    def set(self, name, value):
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [value])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [value])
        else:
            self.fmu.setBoolean([v.valueReference], [value])

    def real_outputs(self):
        refs = [v.valueReference for v in self.md.modelVariables if v.causality in ("output", "local") and v.type == "Real"]
        return self.fmu.getReal(refs)

    def start(self, start_time=0.0, stop_time=None, values=None):
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.fmu.enterInitializationMode()
        for name, value in (values or {}).items():
            self.set(name, value)
        self.fmu.exitInitializationMode()

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]

    def free(self):
        self.fmu.freeInstance()


class Unpacked:
    """One extraction of an FMU, from which many slaves can be made."""

    def __init__(self, path):
        self.path = path
        self.dir = tempfile.mkdtemp(prefix="cuc-cosim-")
        extract(path, self.dir)
        self.md = read_model_description(path)

    def slave(self, **kwargs):
        return Slave(self.path, self.dir, self.md, **kwargs)

    def cleanup(self):
        shutil.rmtree(self.dir, ignore_errors=True)
