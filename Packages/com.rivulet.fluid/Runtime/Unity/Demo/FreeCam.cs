using UnityEngine;

namespace Rivulet.Demo
{
    /// <summary>
    /// A demo camera that orbits a point: right mouse drag (or one finger) orbits, the wheel (or a pinch) zooms,
    /// WASD/QE move the point. Reads Unity's Input Manager, which needs Player Settings > Active Input Handling
    /// set to "Input Manager" or "Both"; with only the Input System package active it logs that once and stays put.
    /// </summary>
    [AddComponentMenu("Rivulet/Demo/Free Cam")]
    public sealed class FreeCam : MonoBehaviour
    {
        [SerializeField] Vector3 pivot = new Vector3(0f, 0.3f, 0f);
        [SerializeField] float distance = 3f;
        [SerializeField] float yaw = 30f;
        [SerializeField] float pitch = 25f;

        [Tooltip("Degrees per pixel of drag.")]
        [SerializeField] float orbitSpeed = 0.25f;

        [Tooltip("Metres per second of WASD/QE.")]
        [SerializeField] float moveSpeed = 1.5f;

        [SerializeField] float minDistance = 0.3f;
        [SerializeField] float maxDistance = 20f;

#if !ENABLE_LEGACY_INPUT_MANAGER
        bool warned;
#endif

        void LateUpdate()
        {
#if ENABLE_LEGACY_INPUT_MANAGER
            ReadInput(Time.unscaledDeltaTime);
#else
            if (!warned)
            {
                warned = true;
                Debug.Log("Rivulet FreeCam: the Input Manager is off (Active Input Handling = Input System); the camera stays where it is.", this);
            }
#endif
            pitch = Mathf.Clamp(pitch, -85f, 85f);
            distance = Mathf.Clamp(distance, minDistance, maxDistance);
            Quaternion rotation = Quaternion.Euler(pitch, yaw, 0f);
            transform.SetPositionAndRotation(pivot - rotation * Vector3.forward * distance, rotation);
        }

#if ENABLE_LEGACY_INPUT_MANAGER
        void ReadInput(float dt)
        {
            if (Input.touchCount == 1)
            {
                Touch touch = Input.GetTouch(0);
                yaw += touch.deltaPosition.x * orbitSpeed;
                pitch -= touch.deltaPosition.y * orbitSpeed;
            }
            else if (Input.touchCount == 2)
            {
                Touch a = Input.GetTouch(0), b = Input.GetTouch(1);
                float now = (a.position - b.position).magnitude;
                float before = (a.position - a.deltaPosition - (b.position - b.deltaPosition)).magnitude;
                if (now > 1f && before > 1f)
                    distance *= before / now;
            }
            if (Input.GetMouseButton(1))
            {
                yaw += Input.GetAxis("Mouse X") * orbitSpeed * 20f;
                pitch -= Input.GetAxis("Mouse Y") * orbitSpeed * 20f;
            }
            distance *= 1f - Input.mouseScrollDelta.y * 0.1f;

            Quaternion heading = Quaternion.Euler(0f, yaw, 0f);
            Vector3 move = Vector3.zero;
            if (Input.GetKey(KeyCode.W)) move += heading * Vector3.forward;
            if (Input.GetKey(KeyCode.S)) move -= heading * Vector3.forward;
            if (Input.GetKey(KeyCode.D)) move += heading * Vector3.right;
            if (Input.GetKey(KeyCode.A)) move -= heading * Vector3.right;
            if (Input.GetKey(KeyCode.E)) move += Vector3.up;
            if (Input.GetKey(KeyCode.Q)) move -= Vector3.up;
            pivot += move * (moveSpeed * dt);
        }
#endif
    }
}
