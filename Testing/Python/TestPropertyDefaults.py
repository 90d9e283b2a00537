# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""XML and C++ defaults can never drift: for EVERY proxy of Plugin/XML/*.xml (parsed here, so
filters added later are covered without editing this test), every property with
default_values and a Set<Name> command is compared with Get<Name>() of a fresh instance of the
proxy's VTK class. The plugin's classes are client-server wrapped but not Python wrapped, so
the getters are called through a probe proxy defined on the fly: same class, one
information-only property per getter, read in a built-in session."""
import glob
import math
import os
import xml.etree.ElementTree as ET
from xml.sax.saxutils import quoteattr
from paraview.simple import *
from paraview import servermanager as sm
import hexshell_testing as T

T.load_plugin(globals())

src = os.environ.get("HEXSHELL_SOURCE_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
xml_files = sorted(glob.glob(os.path.join(src, "Plugin", "XML", "*.xml")))
T.check("found the plugin XML files", len(xml_files) > 0)

pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
HELPERS = {"IntVectorProperty": "SimpleIntInformationHelper",
           "DoubleVectorProperty": "SimpleDoubleInformationHelper",
           "IdTypeVectorProperty": "SimpleIdTypeInformationHelper",
           "StringVectorProperty": "SimpleStringInformationHelper"}


def same(want, got, numeric):
    if len(want) != len(got):
        return False
    for a, b in zip(want, got):
        if numeric:
            a, b = float(a), float(b)
            if not (a == b or math.isclose(a, b, rel_tol=1e-12)):
                return False
        elif a != b:
            return False
    return True


compared = 0
proxies = 0
for path in xml_files:
    root = ET.parse(path).getroot()
    for group in root.iter("ProxyGroup"):
        for proxy in group:
            if proxy.tag not in ("SourceProxy", "Proxy", "WriterProxy") or not proxy.get("class"):
                continue
            pname, cls = proxy.get("name"), proxy.get("class")
            props = []
            for prop in proxy:
                command = prop.get("command") or ""
                if (prop.tag not in HELPERS or prop.get("default_values") is None or
                        not command.startswith("Set") or prop.get("information_only") == "1" or
                        prop.get("repeat_command") == "1" or command == "SetInputArrayToProcess"):
                    continue
                props.append(prop)
            proxies += 1
            if not props:
                continue
            # One probe per getter: a failing pull cannot hide the others.
            for i, prop in enumerate(props):
                probe = "Probe_%s_%d_%d" % (pname, proxies, i)
                getter = "Get" + prop.get("command")[3:]
                definition = ('<ServerManagerConfiguration><ProxyGroup name="hexshell_defaults_probe">'
                              '<Proxy name=%s class=%s><%s name="value" command=%s '
                              'information_only="1"><%s/></%s></Proxy>'
                              '</ProxyGroup></ServerManagerConfiguration>'
                              % (quoteattr(probe), quoteattr(cls), prop.tag, quoteattr(getter),
                                 HELPERS[prop.tag], prop.tag))
                T.check("%s: probe definition loads" % pname, pxm.LoadConfigurationXML(definition))
                p = pxm.NewProxy("hexshell_defaults_probe", probe)
                if not T.check("%s: probe of class %s can be created" % (pname, cls), p is not None):
                    continue
                p.UpdateVTKObjects()
                p.UpdatePropertyInformation()
                info = p.GetProperty("value")
                got = [info.GetElement(k) for k in range(info.GetNumberOfElements())]
                numeric = prop.tag != "StringVectorProperty"
                want = prop.get("default_values").split() if numeric else [prop.get("default_values")]
                T.check("%s.%s: C++ default (%s) %r == XML default %r"
                        % (pname, prop.get("name"), getter, got, want), same(want, got, numeric))
                compared += 1

print("compared %d defaults over %d proxies from %d XML files" % (compared, proxies, len(xml_files)))
T.check_range("number of proxies checked", proxies, 2, 1000)
T.check_range("number of defaults compared", compared, 3, 100000)
T.finish()
