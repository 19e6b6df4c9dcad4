"""The deployment manifests parse and say what docs/deploy.md promises (run by CTest with Debian's
/usr/bin/python3 and python3-yaml): three replicas behind Envoy with gRPC health checks, a
Kubernetes Deployment with native gRPC probes and a grace period longer than the server's drain,
a headless Service, a CPU autoscaler, and a Dockerfile whose runtime stage runs as non-root."""

import pathlib
import sys
import unittest

import yaml

DOCKER = pathlib.Path(sys.argv.pop(1) if len(sys.argv) > 1 else "docker")


def load(name):
    with open(DOCKER / name, encoding="utf-8") as f:
        return yaml.safe_load(f)


class Manifests(unittest.TestCase):
    def test_every_yaml_file_parses(self):
        files = sorted(DOCKER.rglob("*.yaml"))
        self.assertGreaterEqual(len(files), 6)
        for f in files:
            with open(f, encoding="utf-8") as text:
                documents = [d for d in yaml.safe_load_all(text) if d is not None]
            self.assertTrue(documents, f)

    def test_compose_runs_three_replicas_behind_envoy(self):
        services = load("compose.yaml")["services"]
        replicas = [s for s in services if s.startswith("m3plan-")]
        self.assertEqual(len(replicas), 3)
        for r in replicas:
            self.assertEqual(services[r]["image"], "m3plan:latest")
        self.assertIn("50051:50051", services["envoy"]["ports"])
        self.assertEqual(sorted(services["envoy"]["depends_on"]), replicas)

    def test_envoy_balances_round_robin_over_healthy_replicas_with_http2(self):
        config = load("envoy.yaml")["static_resources"]
        cluster = config["clusters"][0]
        self.assertEqual(cluster["lb_policy"], "ROUND_ROBIN")
        options = cluster["typed_extension_protocol_options"]["envoy.extensions.upstreams.http.v3.HttpProtocolOptions"]
        self.assertIn("http2_protocol_options", options["explicit_http_config"])
        self.assertEqual(cluster["health_checks"][0]["grpc_health_check"]["service_name"], "m3plan.v1.Planner")
        hosts = [e["endpoint"]["address"]["socket_address"]["address"]
                 for e in cluster["load_assignment"]["endpoints"][0]["lb_endpoints"]]
        self.assertEqual(hosts, list(load("compose.yaml")["services"])[:3])
        self.assertEqual(config["listeners"][0]["address"]["socket_address"]["port_value"], 50051)

    def test_deployment_probes_grace_and_resources(self):
        deployment = load("k8s/deployment.yaml")
        self.assertEqual(deployment["kind"], "Deployment")
        pod = deployment["spec"]["template"]["spec"]
        drain = load("server.yaml")["drain_grace_s"]
        self.assertGreater(pod["terminationGracePeriodSeconds"], drain)
        self.assertTrue(pod["securityContext"]["runAsNonRoot"])
        container = pod["containers"][0]
        for probe in ("livenessProbe", "readinessProbe", "startupProbe"):
            self.assertEqual(container[probe]["grpc"]["port"], 50051, probe)
        self.assertEqual(container["readinessProbe"]["grpc"]["service"], "m3plan.v1.Planner")
        for kind in ("requests", "limits"):
            self.assertIn("cpu", container["resources"][kind])
            self.assertIn("memory", container["resources"][kind])
        self.assertIn("server-docker.yaml", " ".join(container["args"]))

    def test_headless_service_and_cpu_autoscaler(self):
        service = load("k8s/service.yaml")
        self.assertEqual(service["spec"]["clusterIP"], "None")
        self.assertEqual(service["spec"]["ports"][0]["port"], 50051)
        hpa = load("k8s/hpa.yaml")
        self.assertEqual(hpa["spec"]["scaleTargetRef"]["name"], load("k8s/deployment.yaml")["metadata"]["name"])
        self.assertEqual(hpa["spec"]["metrics"][0]["resource"]["name"], "cpu")

    def test_image_config_serves_every_interface_and_logs_json(self):
        config = load("server.yaml")
        self.assertEqual(config["listen"], "0.0.0.0:50051")
        self.assertEqual(config["log"]["format"], "json")

    def test_dockerfile_runtime_stage_is_non_root_with_a_grpc_healthcheck(self):
        text = (DOCKER / "Dockerfile").read_text(encoding="utf-8")
        runtime = text[text.index("AS runtime"):]
        self.assertIn("USER 10001", runtime)
        self.assertIn("EXPOSE 50051", runtime)
        self.assertIn('"health"]', runtime[runtime.index("HEALTHCHECK"):])
        self.assertIn("stage-runtime.sh", text[:text.index("AS runtime")])
        self.assertNotIn("install-deps", runtime)


if __name__ == "__main__":
    unittest.main()
