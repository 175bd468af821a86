using UnityEngine;
using NVector3 = System.Numerics.Vector3;
using NVector4 = System.Numerics.Vector4;
using NQuaternion = System.Numerics.Quaternion;
using NMatrix4x4 = System.Numerics.Matrix4x4;

namespace Rivulet
{
    /// <summary>Unity's math types to the core's System.Numerics ones and back (same handedness and units).</summary>
    public static class UnityConversions
    {
        public static NVector3 ToCore(this Vector3 v) => new NVector3(v.x, v.y, v.z);

        public static NVector4 ToCore(this Vector4 v) => new NVector4(v.x, v.y, v.z, v.w);

        public static NVector4 ToCore(this Color c) => new NVector4(c.r, c.g, c.b, c.a);

        public static NQuaternion ToCore(this Quaternion q) => new NQuaternion(q.x, q.y, q.z, q.w);

        public static Vector3 ToUnity(this NVector3 v) => new Vector3(v.X, v.Y, v.Z);

        /// <summary>
        /// Unity's column-vector matrix (p' = M p) as the core's row-vector one (p' = p M^T): the transpose, which
        /// has the same memory order, so shaders see the same float4x4.
        /// </summary>
        public static NMatrix4x4 ToCore(this Matrix4x4 m) => new NMatrix4x4(
            m.m00, m.m10, m.m20, m.m30,
            m.m01, m.m11, m.m21, m.m31,
            m.m02, m.m12, m.m22, m.m32,
            m.m03, m.m13, m.m23, m.m33);

        public static Matrix4x4 ToUnity(this NMatrix4x4 m)
        {
            var result = new Matrix4x4();
            result.m00 = m.M11; result.m10 = m.M12; result.m20 = m.M13; result.m30 = m.M14;
            result.m01 = m.M21; result.m11 = m.M22; result.m21 = m.M23; result.m31 = m.M24;
            result.m02 = m.M31; result.m12 = m.M32; result.m22 = m.M33; result.m32 = m.M34;
            result.m03 = m.M41; result.m13 = m.M42; result.m23 = m.M43; result.m33 = m.M44;
            return result;
        }
    }
}
