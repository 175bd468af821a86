using System.Collections.Generic;
using System.Linq;
using UnityEngine;
using UnityEngine.Rendering;

public class PerFrameSins : MonoBehaviour
{
    public float speed;
    [SerializeField] Material material;
    [SerializeField] Renderer target;
    readonly List<int> values = new List<int>();

    void Awake()
    {
        Shader.Find("Hidden/Nothing");
        Resources.Load<Material>("Anything");
        material.SetFloat("_NotPerFrame", 1f);
    }

    void OnEnabled()
    {
        RenderPipelineManager.beginCameraRendering += OnBeginCamera;
    }

    void Start(int wrong)
    {
        Input.GetKey(KeyCode.Space);
#if ENABLE_LEGACY_INPUT_MANAGER
        Input.GetKey(KeyCode.Space);
#endif
    }

    void Update()
    {
        Helper();
    }

    void Helper()
    {
        FindObjectOfType<Camera>();
        Camera main = Camera.main;
        material.SetFloat("_PerFrame", 1f);
        int count = values.Where(v => v > 0).Count();
        var query = from v in values where v > 1 select v;
        target.material = material;
        main.RemoveAllCommandBuffers();
    }

    void OnBeginCamera(ScriptableRenderContext context, Camera camera)
    {
        values.Select(v => v * 2).ToList();
    }
}
