{
  "id": 100, "name": "Announce", "comment": "Publishes the news again and again (PUB/SUB drops what is sent before a subscriber is there).",
  "masterPlan": true, "utilityThreshold": 0.1, "blackboard": [], "variables": [],
  "preCondition": null, "runtimeCondition": null,
  "entryPoints": [{"id": 101, "name": "", "comment": "", "task": "tasks.tsk#2", "state": 110, "plan": 100,
                   "minCardinality": 1, "maxCardinality": 1, "successRequired": false}],
  "states": [
    {"id": 110, "name": "Tell", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": 101,
     "confAbstractPlanWrappers": [
       {"id": 111, "name": "", "comment": "", "abstractPlan": "Publish.beh#20", "configuration": null,
        "keyMapping": {"input": [{"childKey": "topic", "parentKey": null, "value": "news"},
                                 {"childKey": "message", "parentKey": null, "value": "the kettle is on"}],
                       "output": []}}],
     "variableBindings": [], "inTransitions": [121], "outTransitions": [120]},
    {"id": 112, "name": "Again", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": null,
     "confAbstractPlanWrappers": [
       {"id": 113, "name": "", "comment": "", "abstractPlan": "Publish.beh#20", "configuration": null,
        "keyMapping": {"input": [{"childKey": "topic", "parentKey": null, "value": "news"},
                                 {"childKey": "message", "parentKey": null, "value": "the kettle is on"}],
                       "output": []}}],
     "variableBindings": [], "inTransitions": [120], "outTransitions": [121]}
  ],
  "transitions": [
    {"id": 120, "name": "Sent", "comment": "", "inState": 110, "outState": 112,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}},
    {"id": 121, "name": "SentAgain", "comment": "", "inState": 112, "outState": 110,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
